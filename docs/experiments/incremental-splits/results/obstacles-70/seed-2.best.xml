<genotype version="1" fitness="326.5792259638861" generation="75" gait="tumbling" sidewinding_index="0.8118">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <time/>
          <const value="1.8791916927144139"/>
        </mul>
        <sub>
          <sub>
            <pi/>
            <add>
              <const value="1.8174980685724829"/>
              <sub>
                <mul>
                  <time/>
                  <const value="1.8791916927144139"/>
                </mul>
                <sub>
                  <sub>
                    <add>
                      <const value="0.7696182311382425"/>
                      <const value="1.450809042716597"/>
                    </add>
                    <add>
                      <pi/>
                      <sub>
                        <mul>
                          <time/>
                          <const value="1.8791916927144139"/>
                        </mul>
                        <sub>
                          <segment/>
                          <div>
                            <segment/>
                            <pi/>
                          </div>
                        </sub>
                      </sub>
                    </add>
                  </sub>
                  <sin>
                    <add>
                      <cos>
                        <time/>
                      </cos>
                      <const value="0.4326553542190077"/>
                    </add>
                  </sin>
                </sub>
              </sub>
            </add>
          </sub>
          <sin>
            <div>
              <segment/>
              <add>
                <pi/>
                <time/>
              </add>
            </div>
          </sin>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
