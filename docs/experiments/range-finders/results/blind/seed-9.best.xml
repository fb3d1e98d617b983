<genotype version="1" fitness="120.0" generation="19" gait="rolling" sidewinding_index="0.2412">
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
                    <sub>
                      <div>
                        <const value="0.09634028404319417"/>
                        <const value="0.5016283854145918"/>
                      </div>
                      <add>
                        <segment/>
                        <time/>
                      </add>
                    </sub>
                    <cos>
                      <pi/>
                    </cos>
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
              <const value="1.9439121953533145"/>
              <const value="1.9439121953533145"/>
            </mul>
          </cos>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <cos>
        <mul>
          <const value="0.514688913576739"/>
          <adf/>
        </mul>
      </cos>
      <adf/>
    </div>
  </vertical>
</genotype>
