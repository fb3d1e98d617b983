<genotype version="1" fitness="202.7455855099016" generation="29" gait="tumbling" sidewinding_index="0.9698">
  <horizontal>
    <sub>
      <div>
        <add>
          <add>
            <sub>
              <const value="1.6829178524684838"/>
              <time/>
            </sub>
            <sub>
              <sub>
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
                      <const value="1.543380911429368"/>
                      <pi/>
                    </div>
                  </mul>
                  <sub>
                    <div>
                      <segment/>
                      <const value="1.7306323622997986"/>
                    </div>
                    <add>
                      <mul>
                        <const value="1.9581104448851177"/>
                        <time/>
                      </mul>
                      <sub>
                        <time/>
                        <pi/>
                      </sub>
                    </add>
                  </sub>
                </sub>
              </sub>
              <sin>
                <const value="0.7149826480871526"/>
              </sin>
            </sub>
          </add>
          <mul>
            <div>
              <pi/>
              <const value="0.43007535306530875"/>
            </div>
            <time/>
          </mul>
        </add>
        <cos>
          <sub>
            <div>
              <add>
                <sub>
                  <const value="1.7306323622997986"/>
                  <time/>
                </sub>
                <sub>
                  <pi/>
                  <segment/>
                </sub>
              </add>
              <const value="1.7306323622997986"/>
            </div>
            <add>
              <mul>
                <const value="1.9581104448851177"/>
                <time/>
              </mul>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </add>
          </sub>
        </cos>
      </div>
      <cos>
        <sub>
          <div>
            <segment/>
            <const value="1.7306323622997986"/>
          </div>
          <add>
            <mul>
              <const value="1.9581104448851177"/>
              <time/>
            </mul>
            <sub>
              <time/>
              <pi/>
            </sub>
          </add>
        </sub>
      </cos>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <div>
        <time/>
        <div>
          <const value="0.7619269179472012"/>
          <div>
            <segment/>
            <time/>
          </div>
        </div>
      </div>
      <adf/>
    </sub>
  </vertical>
</genotype>
