<genotype version="1" fitness="260.1513049931129" generation="12" gait="tumbling" sidewinding_index="0.986">
  <horizontal>
    <cos>
      <mul>
        <sub>
          <add>
            <const value="0.6959028724405523"/>
            <segment/>
          </add>
          <sub>
            <sub>
              <sub>
                <sub>
                  <sub>
                    <sub>
                      <const value="1.5000319533133477"/>
                      <time/>
                    </sub>
                    <time/>
                  </sub>
                  <time/>
                </sub>
                <time/>
              </sub>
              <time/>
            </sub>
            <time/>
          </sub>
        </sub>
        <cos>
          <const value="0.8878590428552087"/>
        </cos>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <div>
          <adf/>
          <cos>
            <cos>
              <add>
                <pi/>
                <sub>
                  <div>
                    <const value="0.43960193647079016"/>
                    <adf/>
                  </div>
                  <mul>
                    <const value="1.7321362775153086"/>
                    <adf/>
                  </mul>
                </sub>
              </add>
            </cos>
          </cos>
        </div>
        <mul>
          <pi/>
          <pi/>
        </mul>
      </sub>
    </sin>
  </vertical>
</genotype>
