<population size="6">
  <genotype version="1" fitness="77.46371730430043" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <time/>
          <pi/>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <pi/>
              <div>
                <add>
                  <adf/>
                  <const value="1.0013684946431638"/>
                </add>
                <add>
                  <add>
                    <add>
                      <sin>
                        <const value="0.09592059341197912"/>
                      </sin>
                      <sub>
                        <cos>
                          <cos>
                            <add>
                              <cos>
                                <const value="1.5328784132290818"/>
                              </cos>
                              <div>
                                <time/>
                                <segment/>
                              </div>
                            </add>
                          </cos>
                        </cos>
                        <div>
                          <add>
                            <add>
                              <sin>
                                <const value="0.09592059341197912"/>
                              </sin>
                              <sub>
                                <pi/>
                                <segment/>
                              </sub>
                            </add>
                            <segment/>
                          </add>
                          <add>
                            <add>
                              <sin>
                                <const value="0.09592059341197912"/>
                              </sin>
                              <sub>
                                <pi/>
                                <div>
                                  <div>
                                    <segment/>
                                    <adf/>
                                  </div>
                                  <cos>
                                    <adf/>
                                  </cos>
                                </div>
                              </sub>
                            </add>
                            <segment/>
                          </add>
                        </div>
                      </sub>
                    </add>
                    <segment/>
                  </add>
                  <segment/>
                </add>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
            <cos>
              <const value="0.9302157897899392"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="75.96310360580273" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <time/>
          <pi/>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <pi/>
              <div>
                <add>
                  <adf/>
                  <const value="1.0013684946431638"/>
                </add>
                <add>
                  <add>
                    <cos>
                      <const value="0.5012203620113118"/>
                    </cos>
                    <cos>
                      <sub>
                        <add>
                          <sin>
                            <pi/>
                          </sin>
                          <add>
                            <pi/>
                            <pi/>
                          </add>
                        </add>
                        <sub>
                          <sub>
                            <const value="0.4130175825093301"/>
                            <const value="0.8338895030177347"/>
                          </sub>
                          <cos>
                            <time/>
                          </cos>
                        </sub>
                      </sub>
                    </cos>
                  </add>
                  <segment/>
                </add>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
            <cos>
              <const value="0.9302157897899392"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="75.95844513058971" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <time/>
          <pi/>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <pi/>
              <div>
                <add>
                  <adf/>
                  <const value="1.0013684946431638"/>
                </add>
                <add>
                  <add>
                    <add>
                      <sin>
                        <const value="0.09592059341197912"/>
                      </sin>
                      <sub>
                        <cos>
                          <cos>
                            <add>
                              <cos>
                                <const value="1.5328784132290818"/>
                              </cos>
                              <div>
                                <time/>
                                <segment/>
                              </div>
                            </add>
                          </cos>
                        </cos>
                        <div>
                          <add>
                            <adf/>
                            <const value="1.0013684946431638"/>
                          </add>
                          <add>
                            <add>
                              <sin>
                                <cos>
                                  <const value="0.5012203620113118"/>
                                </cos>
                              </sin>
                              <add>
                                <pi/>
                                <pi/>
                              </add>
                            </add>
                            <cos>
                              <div>
                                <pi/>
                                <pi/>
                              </div>
                            </cos>
                          </add>
                        </div>
                      </sub>
                    </add>
                    <segment/>
                  </add>
                  <segment/>
                </add>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
            <cos>
              <const value="0.9302157897899392"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="75.95844513058971" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <segment/>
            <segment/>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <pi/>
              <div>
                <add>
                  <adf/>
                  <const value="1.0013684946431638"/>
                </add>
                <add>
                  <add>
                    <add>
                      <sin>
                        <const value="0.09592059341197912"/>
                      </sin>
                      <sub>
                        <cos>
                          <cos>
                            <add>
                              <cos>
                                <const value="1.5328784132290818"/>
                              </cos>
                              <div>
                                <time/>
                                <segment/>
                              </div>
                            </add>
                          </cos>
                        </cos>
                        <div>
                          <add>
                            <adf/>
                            <const value="1.0013684946431638"/>
                          </add>
                          <add>
                            <add>
                              <sin>
                                <cos>
                                  <const value="0.5012203620113118"/>
                                </cos>
                              </sin>
                              <add>
                                <pi/>
                                <pi/>
                              </add>
                            </add>
                            <cos>
                              <div>
                                <pi/>
                                <pi/>
                              </div>
                            </cos>
                          </add>
                        </div>
                      </sub>
                    </add>
                    <segment/>
                  </add>
                  <segment/>
                </add>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
            <cos>
              <const value="0.9302157897899392"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="75.15256204522629" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <time/>
          <pi/>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <pi/>
              <div>
                <add>
                  <adf/>
                  <const value="1.0013684946431638"/>
                </add>
                <add>
                  <add>
                    <cos>
                      <const value="0.15984056537302305"/>
                    </cos>
                    <cos>
                      <sub>
                        <add>
                          <sin>
                            <cos>
                              <adf/>
                            </cos>
                          </sin>
                          <add>
                            <pi/>
                            <pi/>
                          </add>
                        </add>
                        <sub>
                          <sub>
                            <segment/>
                            <const value="0.8338895030177347"/>
                          </sub>
                          <cos>
                            <time/>
                          </cos>
                        </sub>
                      </sub>
                    </cos>
                  </add>
                  <segment/>
                </add>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
            <cos>
              <const value="0.9302157897899392"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="75.01105068746371" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <time/>
          <pi/>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <pi/>
              <div>
                <add>
                  <adf/>
                  <const value="1.0013684946431638"/>
                </add>
                <add>
                  <add>
                    <cos>
                      <const value="0.15984056537302305"/>
                    </cos>
                    <cos>
                      <sub>
                        <add>
                          <sin>
                            <cos>
                              <adf/>
                            </cos>
                          </sin>
                          <add>
                            <pi/>
                            <pi/>
                          </add>
                        </add>
                        <sub>
                          <sub>
                            <const value="0.4130175825093301"/>
                            <const value="0.8338895030177347"/>
                          </sub>
                          <cos>
                            <time/>
                          </cos>
                        </sub>
                      </sub>
                    </cos>
                  </add>
                  <segment/>
                </add>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
            <cos>
              <const value="0.9302157897899392"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
