<genotype version="1" fitness="296.2937520440682" generation="26" gait="sidewinding" sidewinding_index="0.981">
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
                    <time/>
                    <add>
                      <time/>
                      <add>
                        <const value="0.8222670566925059"/>
                        <add>
                          <mul>
                            <segment/>
                            <const value="0.8598244837080347"/>
                          </mul>
                          <time/>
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
