<genotype version="1" fitness="420.50623748793396" generation="36" gait="tumbling" sidewinding_index="0.902">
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
              <const value="0.8196569800967486"/>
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
                        <pi/>
                        <pi/>
                      </add>
                    </div>
                  </sin>
                </sub>
              </sub>
            </sub>
            <sin>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <cos>
                        <cos>
                          <const value="1.771073492570898"/>
                        </cos>
                      </cos>
                      <mul>
                        <sub>
                          <const value="0.19239421574109383"/>
                          <const value="0.5305394429522003"/>
                        </sub>
                        <div>
                          <time/>
                          <const value="1.6392693045100064"/>
                        </div>
                      </mul>
                    </add>
                    <time/>
                  </sub>
                </cos>
              </cos>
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
