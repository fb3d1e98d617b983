<population size="6">
  <genotype version="1" fitness="222.76950109288404" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <cos>
              <const value="0.8878590428552087"/>
            </cos>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <segment/>
                </add>
              </add>
            </add>
          </mul>
          <sub>
            <pi/>
            <time/>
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
  <genotype version="1" fitness="206.07745002562493" gait="sidewinding">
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
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="205.15733875182897" gait="sidewinding">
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
              <const value="1.3353096873468608"/>
            </div>
            <sub>
              <time/>
              <const value="1.3532737594188071"/>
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
  <genotype version="1" fitness="203.85116765938622" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                </add>
              </add>
            </add>
            <const value="1.3532737594188071"/>
          </div>
          <sub>
            <const value="0.659263816715818"/>
            <const value="1.3532737594188071"/>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="184.93592023183842" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <div>
            <sin>
              <const value="1.3532737594188071"/>
            </sin>
            <segment/>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <pi/>
          <adf/>
        </add>
        <sin>
          <adf/>
        </sin>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="179.02712200469853" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <sub>
                <time/>
                <segment/>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="0.5733234249649499"/>
                </cos>
              </div>
            </add>
            <const value="1.3532737594188071"/>
          </div>
          <sub>
            <pi/>
            <time/>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
