<population generation="69" size="6">
  <genotype version="1" generation="69" fitness="353.8936871220886" gait="tumbling" sidewinding_index="0.9461">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <sub>
              <const value="1.9761466795121414"/>
              <add>
                <const value="1.8174980685724829"/>
                <sub>
                  <mul>
                    <div>
                      <time/>
                      <const value="1.0676202893700495"/>
                    </div>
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
              <pi/>
            </sin>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" generation="69" fitness="353.21783021088294" gait="tumbling" sidewinding_index="0.6796">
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
  <genotype version="1" generation="69" fitness="333.3008099670336" gait="tumbling" sidewinding_index="0.9754">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <time/>
              <const value="1.0676202893700495"/>
            </div>
            <pi/>
          </mul>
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
              <add>
                <const value="1.450809042716597"/>
                <time/>
              </add>
            </sin>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" generation="69" fitness="329.23480635278094" gait="tumbling" sidewinding_index="0.9758">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <time/>
              <const value="1.0676202893700495"/>
            </div>
            <pi/>
          </mul>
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
                  <sin>
                    <pi/>
                  </sin>
                </cos>
              </sub>
            </sin>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" generation="69" fitness="325.58110950005477" gait="tumbling" sidewinding_index="0.9368">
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
              <pi/>
            </sin>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" generation="69" fitness="320.34084224653606" gait="tumbling" sidewinding_index="0.7916">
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
                      <pi/>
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
              <pi/>
            </sin>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
