<population size="6">
  <genotype version="1" fitness="176.7126652931803">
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
  <genotype version="1" fitness="167.91246070207467">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <const value="1.531565040290265"/>
          </mul>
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
                          <const value="1.793759864609765"/>
                          <pi/>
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
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="162.90936840640046">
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
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="161.33571302803546">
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
                          <pi/>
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
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="160.31874582955922">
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
                          <const value="1.793759864609765"/>
                          <pi/>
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
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="157.14469289180792">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <const value="1.8791916927144139"/>
          </mul>
          <sub>
            <sub>
              <mul>
                <pi/>
                <time/>
              </mul>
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
                        <add>
                          <add>
                            <const value="0.125294629721044"/>
                            <segment/>
                          </add>
                          <time/>
                        </add>
                      </add>
                    </div>
                  </sin>
                </sub>
              </sub>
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
