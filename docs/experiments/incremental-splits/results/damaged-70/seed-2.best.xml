<genotype version="1" fitness="176.7126652931803" generation="79" gait="sidewinding" sidewinding_index="0.998">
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
                      <const value="1.0072500878395771"/>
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
            <add>
              <cos>
                <time/>
              </cos>
              <const value="0.4326553542190077"/>
            </add>
          </sin>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <sub>
      <adf/>
      <mul>
        <add>
          <adf/>
          <adf/>
        </add>
        <const value="0.5653721502216991"/>
      </mul>
    </sub>
  </vertical>
</genotype>
