<population size="6">
  <genotype version="1" fitness="246.38400190353832" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <pi/>
            <time/>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.3353096873468608"/>
            </div>
            <sub>
              <time/>
              <const value="1.8972155153142285"/>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <sin>
            <mul>
              <const value="0.8044755325065658"/>
              <adf/>
            </mul>
          </sin>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="226.49547218146782" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <pi/>
            <time/>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.519028483746211"/>
            </div>
            <sub>
              <time/>
              <const value="0.422015354708406"/>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <adf/>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="225.75507495632988" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <pi/>
            <time/>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.519028483746211"/>
            </div>
            <sub>
              <time/>
              <const value="0.422015354708406"/>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="225.75507495632988" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.519028483746211"/>
            </div>
            <sub>
              <time/>
              <const value="0.422015354708406"/>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="223.7687466867359" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <pi/>
            <time/>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.3353096873468608"/>
            </div>
            <sub>
              <time/>
              <const value="0.5852426829227912"/>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <sin>
            <sin>
              <adf/>
            </sin>
          </sin>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="222.7895440291674" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <div>
            <segment/>
            <const value="1.3353096873468608"/>
          </div>
          <sub>
            <const value="1.331839436747393"/>
            <sub>
              <add>
                <cos>
                  <sub>
                    <pi/>
                    <pi/>
                  </sub>
                </cos>
                <sub>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <sub>
                    <div>
                      <segment/>
                      <const value="1.3353096873468608"/>
                    </div>
                    <sub>
                      <time/>
                      <const value="1.3353096873468608"/>
                    </sub>
                  </sub>
                </sub>
              </add>
              <mul>
                <const value="0.7427194345546417"/>
                <segment/>
              </mul>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
</population>
