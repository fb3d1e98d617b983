<genotype version="1" fitness="387.2304448507371" generation="26" gait="tumbling" sidewinding_index="0.9234">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <time/>
          <const value="1.8791916927144139"/>
        </mul>
        <sub>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <sub>
              <const value="1.5365461223528665"/>
              <sub>
                <mul>
                  <time/>
                  <const value="1.768899347376587"/>
                </mul>
                <sub>
                  <sub>
                    <sub>
                      <pi/>
                      <add>
                        <const value="1.8174980685724829"/>
                        <sub>
                          <mul>
                            <time/>
                            <pi/>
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
                      <sub>
                        <mul>
                          <const value="1.809995669297143"/>
                          <pi/>
                        </mul>
                        <cos>
                          <pi/>
                        </cos>
                      </sub>
                    </sin>
                  </sub>
                  <sin>
                    <div>
                      <segment/>
                      <add>
                        <time/>
                        <time/>
                      </add>
                    </div>
                  </sin>
                </sub>
              </sub>
            </sub>
            <sin>
              <const value="1.885954883243546"/>
            </sin>
          </sub>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
