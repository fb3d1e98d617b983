<population size="6">
  <genotype version="1" fitness="142.648158723452" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <const value="0.8222670566925059"/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <div>
                        <const value="0.24786702761399715"/>
                        <segment/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <add>
              <cos>
                <const value="0.6243693716398335"/>
              </cos>
              <add>
                <add>
                  <cos>
                    <sub>
                      <cos>
                        <cos>
                          <adf/>
                        </cos>
                      </cos>
                      <div>
                        <const value="1.4159596372639005"/>
                        <const value="0.18442806556505564"/>
                      </div>
                    </sub>
                  </cos>
                  <sub>
                    <const value="1.447360879033328"/>
                    <cos>
                      <cos>
                        <cos>
                          <cos>
                            <sub>
                              <cos>
                                <const value="1.3209380037964829"/>
                              </cos>
                              <div>
                                <pi/>
                                <const value="0.8210362094344625"/>
                              </div>
                            </sub>
                          </cos>
                        </cos>
                      </cos>
                    </cos>
                  </sub>
                </add>
                <mul>
                  <pi/>
                  <const value="1.8399068597408592"/>
                </mul>
              </add>
            </add>
            <mul>
              <cos>
                <const value="0.6199731037606657"/>
              </cos>
              <pi/>
            </mul>
          </add>
          <mul>
            <cos>
              <time/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="142.44080724398825" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <const value="0.8222670566925059"/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <const value="0.6199007564580008"/>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <add>
              <cos>
                <const value="0.6243693716398335"/>
              </cos>
              <add>
                <add>
                  <cos>
                    <sub>
                      <cos>
                        <cos>
                          <adf/>
                        </cos>
                      </cos>
                      <div>
                        <const value="1.4159596372639005"/>
                        <const value="0.18442806556505564"/>
                      </div>
                    </sub>
                  </cos>
                  <sub>
                    <const value="1.447360879033328"/>
                    <cos>
                      <const value="1.0013684946431638"/>
                    </cos>
                  </sub>
                </add>
                <mul>
                  <pi/>
                  <const value="1.8399068597408592"/>
                </mul>
              </add>
            </add>
            <mul>
              <cos>
                <const value="0.6199731037606657"/>
              </cos>
              <pi/>
            </mul>
          </add>
          <mul>
            <cos>
              <time/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="140.69114482027996" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <pi/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <div>
                        <const value="0.24786702761399715"/>
                        <segment/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <add>
              <cos>
                <const value="0.6243693716398335"/>
              </cos>
              <add>
                <add>
                  <cos>
                    <sub>
                      <cos>
                        <cos>
                          <time/>
                        </cos>
                      </cos>
                      <div>
                        <const value="1.4159596372639005"/>
                        <const value="0.18442806556505564"/>
                      </div>
                    </sub>
                  </cos>
                  <sub>
                    <cos>
                      <cos>
                        <sub>
                          <cos>
                            <const value="0.6199731037606657"/>
                          </cos>
                          <div>
                            <const value="1.4159596372639005"/>
                            <const value="1.9712122144631017"/>
                          </div>
                        </sub>
                      </cos>
                    </cos>
                    <div>
                      <div>
                        <segment/>
                        <pi/>
                      </div>
                      <const value="0.8210362094344625"/>
                    </div>
                  </sub>
                </add>
                <mul>
                  <pi/>
                  <const value="1.8399068597408592"/>
                </mul>
              </add>
            </add>
            <mul>
              <cos>
                <cos>
                  <cos>
                    <const value="1.4159596372639005"/>
                  </cos>
                </cos>
              </cos>
              <pi/>
            </mul>
          </add>
          <mul>
            <cos>
              <time/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="140.68001474781022" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <pi/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <div>
                        <const value="0.24786702761399715"/>
                        <segment/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <add>
              <cos>
                <const value="0.6243693716398335"/>
              </cos>
              <add>
                <add>
                  <cos>
                    <sub>
                      <cos>
                        <cos>
                          <adf/>
                        </cos>
                      </cos>
                      <div>
                        <const value="1.4159596372639005"/>
                        <const value="0.18442806556505564"/>
                      </div>
                    </sub>
                  </cos>
                  <sub>
                    <cos>
                      <cos>
                        <sub>
                          <cos>
                            <const value="0.6199731037606657"/>
                          </cos>
                          <div>
                            <const value="1.4159596372639005"/>
                            <const value="1.9712122144631017"/>
                          </div>
                        </sub>
                      </cos>
                    </cos>
                    <div>
                      <div>
                        <segment/>
                        <pi/>
                      </div>
                      <const value="0.8210362094344625"/>
                    </div>
                  </sub>
                </add>
                <mul>
                  <pi/>
                  <const value="1.8399068597408592"/>
                </mul>
              </add>
            </add>
            <mul>
              <cos>
                <const value="0.6199731037606657"/>
              </cos>
              <pi/>
            </mul>
          </add>
          <mul>
            <cos>
              <time/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="140.50729322546687" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <const value="0.8222670566925059"/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <div>
                        <const value="0.24786702761399715"/>
                        <segment/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <cos>
            <sub>
              <cos>
                <cos>
                  <cos>
                    <sub>
                      <cos>
                        <cos>
                          <cos>
                            <cos>
                              <sub>
                                <cos>
                                  <const value="1.3209380037964829"/>
                                </cos>
                                <div>
                                  <div>
                                    <segment/>
                                    <pi/>
                                  </div>
                                  <const value="0.8210362094344625"/>
                                </div>
                              </sub>
                            </cos>
                          </cos>
                        </cos>
                      </cos>
                      <div>
                        <const value="1.4159596372639005"/>
                        <const value="0.7544441189844526"/>
                      </div>
                    </sub>
                  </cos>
                </cos>
              </cos>
              <div>
                <const value="1.4159596372639005"/>
                <const value="1.9712122144631017"/>
              </div>
            </sub>
          </cos>
          <sub>
            <cos>
              <cos>
                <const value="0.6199731037606657"/>
              </cos>
            </cos>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.18442806556505564"/>
            </div>
          </sub>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="138.6323438068972" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <const value="0.8222670566925059"/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <div>
                        <const value="0.24786702761399715"/>
                        <segment/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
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
              <cos>
                <const value="1.3209380037964829"/>
              </cos>
              <div>
                <div>
                  <div>
                    <segment/>
                    <pi/>
                  </div>
                  <const value="0.8210362094344625"/>
                </div>
                <const value="0.8210362094344625"/>
              </div>
            </sub>
          </cos>
          <sub>
            <mul>
              <cos>
                <time/>
              </cos>
              <cos>
                <adf/>
              </cos>
            </mul>
            <sub>
              <add>
                <adf/>
                <pi/>
              </add>
              <sin>
                <adf/>
              </sin>
            </sub>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
