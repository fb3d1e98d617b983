<genotype version="1" fitness="376.4933214228472" generation="19" gait="tumbling" sidewinding_index="0.1246">
  <horizontal>
    <cos>
      <add>
        <sub>
          <mul>
            <div>
              <cos>
                <add>
                  <time/>
                  <const value="1.6338821087923772"/>
                </add>
              </cos>
              <div>
                <pi/>
                <sub>
                  <pi/>
                  <const value="0.7549361387501212"/>
                </sub>
              </div>
            </div>
            <div>
              <const value="0.0635546525907782"/>
              <time/>
            </div>
          </mul>
          <sub>
            <mul>
              <time/>
              <pi/>
            </mul>
            <add>
              <sub>
                <mul>
                  <div>
                    <cos>
                      <add>
                        <mul>
                          <time/>
                          <const value="1.632721940158215"/>
                        </mul>
                        <cos>
                          <pi/>
                        </cos>
                      </add>
                    </cos>
                    <sin>
                      <div>
                        <const value="0.8146479959102817"/>
                        <const value="0.9581679176123814"/>
                      </div>
                    </sin>
                  </div>
                  <div>
                    <const value="0.0635546525907782"/>
                    <time/>
                  </div>
                </mul>
                <sub>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <add>
                    <time/>
                    <const value="1.6338821087923772"/>
                  </add>
                </sub>
              </sub>
              <div>
                <segment/>
                <pi/>
              </div>
            </add>
          </sub>
        </sub>
        <div>
          <segment/>
          <pi/>
        </div>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <pi/>
      <mul>
        <adf/>
        <cos>
          <const value="1.1972345463971779"/>
        </cos>
      </mul>
    </mul>
  </vertical>
</genotype>
