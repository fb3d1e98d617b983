<population size="6">
  <genotype version="1" fitness="326.5792259638861">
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
  <genotype version="1" fitness="314.8716345117561">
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
                        <const value="0.24972887564207857"/>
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
  <genotype version="1" fitness="312.12005463100775">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <sub>
              <pi/>
              <add>
                <pi/>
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
              <time/>
            </sin>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="302.0445872488576">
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
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="299.5211809766561">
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
                        <time/>
                        <pi/>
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
  <genotype version="1" fitness="285.3474200529733">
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
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
