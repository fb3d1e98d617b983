<genotype version="1" fitness="161.0675697982284" generation="76" gait="sidewinding" sidewinding_index="0.9983">
  <horizontal>
    <sin>
      <cos>
        <add>
          <mul>
            <add>
              <pi/>
              <const value="1.1703545198855914"/>
            </add>
            <mul>
              <time/>
              <const value="0.9131626549350835"/>
            </mul>
          </mul>
          <sub>
            <sin>
              <cos>
                <add>
                  <mul>
                    <add>
                      <pi/>
                      <const value="1.1703545198855914"/>
                    </add>
                    <segment/>
                  </mul>
                  <sub>
                    <const value="0.37464212240559114"/>
                    <mul>
                      <segment/>
                      <pi/>
                    </mul>
                  </sub>
                </add>
              </cos>
            </sin>
            <mul>
              <segment/>
              <pi/>
            </mul>
          </sub>
        </add>
      </cos>
    </sin>
  </horizontal>
  <vertical>
    <add>
      <adf/>
      <adf/>
    </add>
  </vertical>
</genotype>
