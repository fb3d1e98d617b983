<population size="6">
  <genotype version="1" fitness="203.2082305659927">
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
  <genotype version="1" fitness="126.6912352795556">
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
                    <mul>
                      <div>
                        <time/>
                        <const value="1.0676202893700495"/>
                      </div>
                      <pi/>
                    </mul>
                    <sub>
                      <mul>
                        <sub>
                          <const value="0.473999750570232"/>
                          <sin>
                            <add>
                              <cos>
                                <time/>
                              </cos>
                              <const value="0.4326553542190077"/>
                            </add>
                          </sin>
                        </sub>
                        <cos>
                          <div>
                            <const value="0.9351545839245476"/>
                            <segment/>
                          </div>
                        </cos>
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
                          <sin>
                            <time/>
                          </sin>
                        </sin>
                      </sub>
                    </sub>
                  </sub>
                </sub>
              </add>
            </sub>
            <sin>
              <sub>
                <mul>
                  <div>
                    <time/>
                    <const value="1.0676202893700495"/>
                  </div>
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
  <genotype version="1" fitness="121.13412253618988">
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
  <genotype version="1" fitness="83.49403419326924">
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
                  <mul>
                    <time/>
                    <const value="0.24972887564207857"/>
                  </mul>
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
  <genotype version="1" fitness="63.94285022089758">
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
                      <const value="1.450809042716597"/>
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
  <genotype version="1" fitness="54.5380997655605">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <sub>
              <const value="0.473999750570232"/>
              <sin>
                <add>
                  <cos>
                    <time/>
                  </cos>
                  <const value="0.4326553542190077"/>
                </add>
              </sin>
            </sub>
            <cos>
              <div>
                <const value="0.9351545839245476"/>
                <segment/>
              </div>
            </cos>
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
              <sin>
                <time/>
              </sin>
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
