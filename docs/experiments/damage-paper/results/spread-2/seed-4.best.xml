<genotype version="1" fitness="261.4004256264492" generation="18" gait="sidewinding" sidewinding_index="0.9837">
  <horizontal>
    <mul>
      <sin>
        <mul>
          <cos>
            <const value="0.8878590428552087"/>
          </cos>
          <add>
            <const value="0.26499724559793125"/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <const value="0.26499724559793125"/>
                      <add>
                        <time/>
                        <add>
                          <time/>
                          <add>
                            <mul>
                              <segment/>
                              <const value="0.8598244837080347"/>
                            </mul>
                            <const value="1.319144745033523"/>
                          </add>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </sin>
      <mul>
        <div>
          <const value="1.4370166595814393"/>
          <mul>
            <pi/>
            <segment/>
          </mul>
        </div>
        <segment/>
      </mul>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.7321362775153086"/>
      <adf/>
    </mul>
  </vertical>
</genotype>
