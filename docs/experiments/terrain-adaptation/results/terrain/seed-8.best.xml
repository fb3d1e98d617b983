<genotype version="1" fitness="420.097023550542" generation="25" gait="tumbling" sidewinding_index="0.919">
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
                        <const value="1.49307710453869"/>
                        <cos>
                          <sub>
                            <add>
                              <time/>
                              <time/>
                            </add>
                            <time/>
                          </sub>
                        </cos>
                      </sub>
                    </sin>
                  </sub>
                  <sin>
                    <div>
                      <segment/>
                      <const value="0.15526349766641756"/>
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
