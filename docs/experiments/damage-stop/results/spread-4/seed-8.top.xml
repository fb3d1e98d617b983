<population size="6">
  <genotype version="1" fitness="135.47707735112309" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <pi/>
            <time/>
          </mul>
          <add>
            <time/>
            <add>
              <segment/>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <time/>
              <adf/>
            </sub>
          </cos>
          <sub>
            <add>
              <segment/>
              <time/>
            </add>
            <div>
              <add>
                <cos>
                  <div>
                    <adf/>
                    <sin>
                      <time/>
                    </sin>
                  </div>
                </cos>
                <cos>
                  <sub>
                    <time/>
                    <adf/>
                  </sub>
                </cos>
              </add>
              <sub>
                <mul>
                  <mul>
                    <add>
                      <mul>
                        <segment/>
                        <const value="1.7542225049190896"/>
                      </mul>
                      <mul>
                        <segment/>
                        <adf/>
                      </mul>
                    </add>
                    <add>
                      <add>
                        <adf/>
                        <sub>
                          <time/>
                          <sub>
                            <div>
                              <const value="1.4159596372639005"/>
                              <const value="0.8210362094344625"/>
                            </div>
                            <cos>
                              <cos>
                                <cos>
                                  <adf/>
                                </cos>
                              </cos>
                            </cos>
                          </sub>
                        </sub>
                      </add>
                      <add>
                        <segment/>
                        <const value="1.9714249622689397"/>
                      </add>
                    </add>
                  </mul>
                  <div>
                    <div>
                      <sin>
                        <time/>
                      </sin>
                      <div>
                        <segment/>
                        <segment/>
                      </div>
                    </div>
                    <sin>
                      <add>
                        <pi/>
                        <adf/>
                      </add>
                    </sin>
                  </div>
                </mul>
                <cos>
                  <time/>
                </cos>
              </sub>
            </div>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="134.0450856161341" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <pi/>
            <time/>
          </mul>
          <add>
            <segment/>
            <add>
              <time/>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <div>
                <add>
                  <cos>
                    <const value="0.5012203620113118"/>
                  </cos>
                  <cos>
                    <sub>
                      <cos>
                        <cos>
                          <mul>
                            <adf/>
                            <sin>
                              <adf/>
                            </sin>
                          </mul>
                        </cos>
                      </cos>
                      <div>
                        <add>
                          <cos>
                            <sub>
                              <cos>
                                <sin>
                                  <add>
                                    <mul>
                                      <segment/>
                                      <const value="1.7542225049190896"/>
                                    </mul>
                                    <mul>
                                      <segment/>
                                      <adf/>
                                    </mul>
                                  </add>
                                </sin>
                              </cos>
                              <div>
                                <const value="1.4159596372639005"/>
                                <const value="0.8210362094344625"/>
                              </div>
                            </sub>
                          </cos>
                          <sub>
                            <div>
                              <const value="1.4159596372639005"/>
                              <const value="0.8210362094344625"/>
                            </div>
                            <cos>
                              <div>
                                <add>
                                  <cos>
                                    <const value="1.3209380037964829"/>
                                  </cos>
                                  <sub>
                                    <div>
                                      <const value="1.4159596372639005"/>
                                      <const value="0.8210362094344625"/>
                                    </div>
                                    <cos>
                                      <const value="0.8210362094344625"/>
                                    </cos>
                                  </sub>
                                </add>
                                <adf/>
                              </div>
                            </cos>
                          </sub>
                        </add>
                        <adf/>
                      </div>
                    </sub>
                  </cos>
                </add>
                <sub>
                  <add>
                    <cos>
                      <const value="0.5012203620113118"/>
                    </cos>
                    <cos>
                      <sub>
                        <time/>
                        <adf/>
                      </sub>
                    </cos>
                  </add>
                  <div>
                    <add>
                      <cos>
                        <const value="1.3209380037964829"/>
                      </cos>
                      <sub>
                        <div>
                          <const value="1.4159596372639005"/>
                          <const value="0.8210362094344625"/>
                        </div>
                        <cos>
                          <sin>
                            <cos>
                              <adf/>
                            </cos>
                          </sin>
                        </cos>
                      </sub>
                    </add>
                    <sub>
                      <add>
                        <segment/>
                        <time/>
                      </add>
                      <div>
                        <const value="1.4159596372639005"/>
                        <const value="0.8210362094344625"/>
                      </div>
                    </sub>
                  </div>
                </sub>
              </div>
              <mul>
                <segment/>
                <adf/>
              </mul>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="134.0450856161341" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <add>
            <segment/>
            <add>
              <time/>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <div>
                <add>
                  <cos>
                    <const value="0.5012203620113118"/>
                  </cos>
                  <cos>
                    <sub>
                      <cos>
                        <cos>
                          <mul>
                            <adf/>
                            <sin>
                              <adf/>
                            </sin>
                          </mul>
                        </cos>
                      </cos>
                      <div>
                        <add>
                          <cos>
                            <sub>
                              <cos>
                                <sin>
                                  <add>
                                    <mul>
                                      <segment/>
                                      <const value="1.7542225049190896"/>
                                    </mul>
                                    <mul>
                                      <segment/>
                                      <adf/>
                                    </mul>
                                  </add>
                                </sin>
                              </cos>
                              <div>
                                <const value="1.4159596372639005"/>
                                <const value="0.8210362094344625"/>
                              </div>
                            </sub>
                          </cos>
                          <sub>
                            <div>
                              <const value="1.4159596372639005"/>
                              <const value="0.8210362094344625"/>
                            </div>
                            <cos>
                              <div>
                                <add>
                                  <cos>
                                    <const value="1.3209380037964829"/>
                                  </cos>
                                  <sub>
                                    <div>
                                      <const value="1.4159596372639005"/>
                                      <const value="0.8210362094344625"/>
                                    </div>
                                    <cos>
                                      <const value="0.8210362094344625"/>
                                    </cos>
                                  </sub>
                                </add>
                                <adf/>
                              </div>
                            </cos>
                          </sub>
                        </add>
                        <adf/>
                      </div>
                    </sub>
                  </cos>
                </add>
                <sub>
                  <add>
                    <cos>
                      <const value="0.5012203620113118"/>
                    </cos>
                    <cos>
                      <sub>
                        <time/>
                        <adf/>
                      </sub>
                    </cos>
                  </add>
                  <div>
                    <add>
                      <cos>
                        <const value="1.3209380037964829"/>
                      </cos>
                      <sub>
                        <div>
                          <const value="1.4159596372639005"/>
                          <const value="0.8210362094344625"/>
                        </div>
                        <cos>
                          <sin>
                            <cos>
                              <adf/>
                            </cos>
                          </sin>
                        </cos>
                      </sub>
                    </add>
                    <sub>
                      <add>
                        <segment/>
                        <time/>
                      </add>
                      <div>
                        <const value="1.4159596372639005"/>
                        <const value="0.8210362094344625"/>
                      </div>
                    </sub>
                  </div>
                </sub>
              </div>
              <mul>
                <segment/>
                <adf/>
              </mul>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="132.61182280019338" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <add>
              <pi/>
              <time/>
            </add>
            <sub>
              <sub>
                <mul>
                  <const value="0.40416317797031365"/>
                  <pi/>
                </mul>
                <segment/>
              </sub>
              <time/>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <cos>
                <sin>
                  <add>
                    <adf/>
                    <sub>
                      <time/>
                      <sub>
                        <time/>
                        <pi/>
                      </sub>
                    </sub>
                  </add>
                </sin>
              </cos>
              <div>
                <const value="1.4159596372639005"/>
                <const value="0.8210362094344625"/>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
            <cos>
              <sin>
                <pi/>
              </sin>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="132.61182280019338" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <add>
              <pi/>
              <time/>
            </add>
            <sub>
              <sub>
                <mul>
                  <const value="0.40416317797031365"/>
                  <pi/>
                </mul>
                <segment/>
              </sub>
              <time/>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <cos>
                <sin>
                  <add>
                    <adf/>
                    <const value="1.0013684946431638"/>
                  </add>
                </sin>
              </cos>
              <div>
                <const value="1.4159596372639005"/>
                <const value="0.8210362094344625"/>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
            <cos>
              <sin>
                <pi/>
              </sin>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="132.61182280019338" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <add>
              <pi/>
              <time/>
            </add>
            <sub>
              <sub>
                <mul>
                  <const value="0.40416317797031365"/>
                  <pi/>
                </mul>
                <segment/>
              </sub>
              <time/>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <cos>
                <sin>
                  <const value="0.09592059341197912"/>
                </sin>
              </cos>
              <div>
                <mul>
                  <mul>
                    <pi/>
                    <segment/>
                  </mul>
                  <add>
                    <adf/>
                    <pi/>
                  </add>
                </mul>
                <segment/>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
