<genotype version="1" fitness="241.23292344036017" generation="16" gait="sidewinding" sidewinding_index="0.9915">
  <horizontal>
    <mul>
      <sin>
        <mul>
          <cos>
            <const value="0.8878590428552087"/>
          </cos>
          <add>
            <pi/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <add>
                      <pi/>
                      <const value="1.595798316071711"/>
                    </add>
                    <add>
                      <time/>
                      <add>
                        <time/>
                        <add>
                          <const value="0.43356786281993176"/>
                          <add>
                            <time/>
                            <add>
                              <time/>
                              <segment/>
                            </add>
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
