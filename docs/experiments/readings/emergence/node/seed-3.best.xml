<genotype version="1" fitness="260.0062116781257" generation="77" gait="sidewinding" sidewinding_index="0.9927">
  <horizontal>
    <cos>
      <mul>
        <const value="0.76393447333633"/>
        <add>
          <div>
            <const value="0.8520423424009718"/>
            <add>
              <div>
                <div>
                  <cos>
                    <sin>
                      <div>
                        <segment/>
                        <segment/>
                      </div>
                    </sin>
                  </cos>
                  <pi/>
                </div>
                <const value="1.4592952088892694"/>
              </div>
              <add>
                <const value="1.419444609740252"/>
                <segment/>
              </add>
            </add>
          </div>
          <add>
            <div>
              <const value="0.8520423424009718"/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <const value="1.9903883527866943"/>
                  </add>
                </add>
              </add>
            </div>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <div>
                        <time/>
                        <const value="0.5352836186500951"/>
                      </div>
                      <segment/>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <const value="0.8273470942750414"/>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </mul>
  </vertical>
</genotype>
