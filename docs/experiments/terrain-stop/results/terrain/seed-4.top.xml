<population size="6">
  <genotype version="1" fitness="241.59734955467925" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
              <div>
                <cos>
                  <const value="1.0913356688191762"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="229.9428211637687" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <time/>
                <const value="1.917416762404819"/>
              </sub>
              <div>
                <cos>
                  <const value="1.0913356688191762"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.3353096873468608"/>
              </div>
              <time/>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="229.3401266252324" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <div>
              <cos>
                <const value="1.0913356688191762"/>
              </cos>
              <pi/>
            </div>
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
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <adf/>
          <const value="0.9429402794823778"/>
        </mul>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="228.94722100643935" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <time/>
                <const value="1.917416762404819"/>
              </sub>
              <div>
                <cos>
                  <cos>
                    <const value="0.10651856272078586"/>
                  </cos>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.3353096873468608"/>
              </div>
              <time/>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="224.35667774907208" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <const value="1.0913356688191762"/>
          </mul>
          <sub>
            <mul>
              <time/>
              <const value="1.7996308579690568"/>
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
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="222.31750755936773" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <sub>
              <div>
                <segment/>
                <const value="1.3353096873468608"/>
              </div>
              <sub>
                <div>
                  <segment/>
                  <const value="1.4708436153728903"/>
                </div>
                <sub>
                  <time/>
                  <const value="1.8972155153142285"/>
                </sub>
              </sub>
            </sub>
            <div>
              <cos>
                <const value="1.0913356688191762"/>
              </cos>
              <pi/>
            </div>
          </mul>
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
              <time/>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
</population>
