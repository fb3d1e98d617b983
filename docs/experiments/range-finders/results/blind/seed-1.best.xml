<genotype version="1" fitness="120.0" generation="9" gait="rolling" sidewinding_index="0.1945">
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
              <const value="1.9439121953533145"/>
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
          <const value="0.514688913576739"/>
        </sub>
        <sin>
          <div>
            <time/>
            <const value="1.596250331619244"/>
          </div>
        </sin>
      </mul>
      <adf/>
    </div>
  </vertical>
</genotype>
