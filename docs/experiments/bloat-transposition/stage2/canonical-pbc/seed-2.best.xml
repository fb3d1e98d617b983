<genotype version="1" fitness="120.0" generation="25" gait="rolling" sidewinding_index="0.2319">
  <horizontal>
    <cos>
      <sub>
        <time/>
        <sub>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <sub>
              <sub>
                <segment/>
                <mul>
                  <sub>
                    <segment/>
                    <time/>
                  </sub>
                  <add>
                    <pi/>
                    <pi/>
                  </add>
                </mul>
              </sub>
              <segment/>
            </sub>
          </sub>
          <cos>
            <mul>
              <const value="1.4996938619265334"/>
              <const value="1.4996938619265334"/>
            </mul>
          </cos>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <mul>
        <sub>
          <pi/>
          <lrf/>
        </sub>
        <sin>
          <div>
            <time/>
            <const value="1.6034218508221405"/>
          </div>
        </sin>
      </mul>
      <adf/>
    </div>
  </vertical>
  <sensor orientation="-1.2820338782354916" range="0.5199462325874528" threshold="0.1686686807587972"/>
</genotype>
