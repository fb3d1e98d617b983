<population size="6">
  <genotype version="1" fitness="47.18221384894107">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <const value="0.036271369298794376"/>
            <pi/>
          </mul>
          <sub>
            <pi/>
            <add>
              <const value="0.6933297868318082"/>
              <sub>
                <mul>
                  <time/>
                  <const value="1.8791916927144139"/>
                </mul>
                <sub>
                  <segment/>
                  <div>
                    <segment/>
                    <add>
                      <sin>
                        <pi/>
                      </sin>
                      <const value="0.6592114628942527"/>
                    </add>
                  </div>
                </sub>
              </sub>
            </add>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="46.40863324919536">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <const value="1.8791916927144139"/>
          </mul>
          <sub>
            <pi/>
            <add>
              <const value="0.6933297868318082"/>
              <sub>
                <mul>
                  <time/>
                  <const value="1.8791916927144139"/>
                </mul>
                <sub>
                  <const value="1.4674842547079923"/>
                  <sub>
                    <sin>
                      <pi/>
                    </sin>
                    <sub>
                      <segment/>
                      <div>
                        <segment/>
                        <add>
                          <sin>
                            <pi/>
                          </sin>
                          <const value="0.6592114628942527"/>
                        </add>
                      </div>
                    </sub>
                  </sub>
                </sub>
              </sub>
            </add>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="45.816110585512575">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <pi/>
              <pi/>
            </div>
            <segment/>
          </sub>
          <sub>
            <pi/>
            <add>
              <const value="0.6933297868318082"/>
              <sub>
                <mul>
                  <time/>
                  <const value="1.8791916927144139"/>
                </mul>
                <sub>
                  <segment/>
                  <div>
                    <segment/>
                    <add>
                      <sin>
                        <sub>
                          <pi/>
                          <add>
                            <pi/>
                            <pi/>
                          </add>
                        </sub>
                      </sin>
                      <const value="0.6592114628942527"/>
                    </add>
                  </div>
                </sub>
              </sub>
            </add>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="45.05820020067211">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <pi/>
              <pi/>
            </div>
            <segment/>
          </sub>
          <sub>
            <pi/>
            <add>
              <const value="0.6933297868318082"/>
              <sub>
                <mul>
                  <time/>
                  <const value="1.8791916927144139"/>
                </mul>
                <sub>
                  <segment/>
                  <div>
                    <segment/>
                    <add>
                      <sin>
                        <pi/>
                      </sin>
                      <const value="0.6592114628942527"/>
                    </add>
                  </div>
                </sub>
              </sub>
            </add>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="44.40043257165646">
    <horizontal>
      <cos>
        <sub>
          <const value="1.4674842547079923"/>
          <sub>
            <pi/>
            <add>
              <const value="0.6933297868318082"/>
              <sub>
                <mul>
                  <time/>
                  <const value="1.8791916927144139"/>
                </mul>
                <sub>
                  <const value="1.4674842547079923"/>
                  <sub>
                    <cos>
                      <sin>
                        <div>
                          <const value="0.9302635688960277"/>
                          <const value="1.7574713121621608"/>
                        </div>
                      </sin>
                    </cos>
                    <sub>
                      <pi/>
                      <add>
                        <const value="0.6933297868318082"/>
                        <sub>
                          <mul>
                            <time/>
                            <const value="1.8791916927144139"/>
                          </mul>
                          <sub>
                            <segment/>
                            <div>
                              <segment/>
                              <add>
                                <sin>
                                  <pi/>
                                </sin>
                                <const value="0.6592114628942527"/>
                              </add>
                            </div>
                          </sub>
                        </sub>
                      </add>
                    </sub>
                  </sub>
                </sub>
              </sub>
            </add>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="44.38142325255492">
    <horizontal>
      <cos>
        <sub>
          <const value="1.4674842547079923"/>
          <sub>
            <pi/>
            <add>
              <const value="0.6933297868318082"/>
              <sub>
                <mul>
                  <time/>
                  <const value="1.8791916927144139"/>
                </mul>
                <sub>
                  <segment/>
                  <div>
                    <segment/>
                    <add>
                      <sin>
                        <pi/>
                      </sin>
                      <const value="0.6592114628942527"/>
                    </add>
                  </div>
                </sub>
              </sub>
            </add>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
