<genotype version="1" fitness="180.69989164758906" generation="29" gait="sidewinding" sidewinding_index="0.9941">
  <horizontal>
    <cos>
      <add>
        <mul>
          <time/>
          <pi/>
        </mul>
        <sub>
          <div>
            <add>
              <segment/>
              <pi/>
            </add>
            <const value="1.115069890856281"/>
          </div>
          <sub>
            <pi/>
            <time/>
          </sub>
        </sub>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <cos>
          <cos>
            <adf/>
          </cos>
        </cos>
        <adf/>
      </mul>
      <sub>
        <add>
          <time/>
          <segment/>
        </add>
        <sin>
          <sub>
            <div>
              <sin>
                <pi/>
              </sin>
              <mul>
                <sub>
                  <const value="0.15491018935945622"/>
                  <const value="0.6780507492986201"/>
                </sub>
                <div>
                  <add>
                    <const value="0.5132611144190156"/>
                    <const value="0.25537215606162245"/>
                  </add>
                  <segment/>
                </div>
              </mul>
            </div>
            <segment/>
          </sub>
        </sin>
      </sub>
    </mul>
  </vertical>
</genotype>
