<population size="6">
  <genotype version="1" fitness="87.14530196019292" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <mul>
              <pi/>
              <time/>
            </mul>
            <mul>
              <const value="1.3532737594188071"/>
              <const value="0.7849044978529081"/>
            </mul>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <add>
                <add>
                  <const value="0.8338895030177347"/>
                  <time/>
                </add>
                <mul>
                  <cos>
                    <sub>
                      <div>
                        <const value="1.0013684946431638"/>
                        <const value="0.8210362094344625"/>
                      </div>
                      <cos>
                        <sin>
                          <segment/>
                        </sin>
                      </cos>
                    </sub>
                  </cos>
                  <add>
                    <const value="0.040963520728220626"/>
                    <time/>
                  </add>
                </mul>
              </add>
              <div>
                <add>
                  <div>
                    <const value="1.4159596372639005"/>
                    <const value="0.8210362094344625"/>
                  </div>
                  <add>
                    <pi/>
                    <const value="1.6625022172705624"/>
                  </add>
                </add>
                <sub>
                  <sub>
                    <div>
                      <adf/>
                      <time/>
                    </div>
                    <const value="0.8338895030177347"/>
                  </sub>
                  <cos>
                    <adf/>
                  </cos>
                </sub>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="1.0013684946431638"/>
            </div>
            <cos>
              <const value="1.4112978747619978"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="75.05375515833568" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <mul>
              <pi/>
              <time/>
            </mul>
            <mul>
              <const value="1.3532737594188071"/>
              <const value="0.7849044978529081"/>
            </mul>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <add>
                <add>
                  <const value="0.4367111897366249"/>
                  <time/>
                </add>
                <mul>
                  <pi/>
                  <pi/>
                </mul>
              </add>
              <div>
                <add>
                  <cos>
                    <time/>
                  </cos>
                  <cos>
                    <sub>
                      <cos>
                        <cos>
                          <const value="1.3209380037964829"/>
                        </cos>
                      </cos>
                      <div>
                        <adf/>
                        <time/>
                      </div>
                    </sub>
                  </cos>
                </add>
                <sub>
                  <sub>
                    <div>
                      <adf/>
                      <time/>
                    </div>
                    <const value="0.8338895030177347"/>
                  </sub>
                  <cos>
                    <segment/>
                  </cos>
                </sub>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="1.0013684946431638"/>
            </div>
            <cos>
              <const value="1.4112978747619978"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="74.91236379933626" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <mul>
              <const value="1.3532737594188071"/>
              <const value="0.7849044978529081"/>
            </mul>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <adf/>
                              <adf/>
                            </add>
                            <segment/>
                          </add>
                          <sub>
                            <const value="0.16620624971465414"/>
                            <adf/>
                          </sub>
                        </sub>
                      </cos>
                      <sub>
                        <sub>
                          <const value="1.4159596372639005"/>
                          <adf/>
                        </sub>
                        <add>
                          <pi/>
                          <adf/>
                        </add>
                      </sub>
                    </add>
                    <mul>
                      <pi/>
                      <pi/>
                    </mul>
                  </add>
                  <mul>
                    <cos>
                      <pi/>
                    </cos>
                    <pi/>
                  </mul>
                </add>
                <mul>
                  <pi/>
                  <pi/>
                </mul>
              </add>
              <div>
                <add>
                  <cos>
                    <time/>
                  </cos>
                  <cos>
                    <sub>
                      <cos>
                        <cos>
                          <const value="1.3209380037964829"/>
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
                  </cos>
                </add>
                <sub>
                  <sub>
                    <div>
                      <adf/>
                      <time/>
                    </div>
                    <const value="0.8338895030177347"/>
                  </sub>
                  <cos>
                    <segment/>
                  </cos>
                </sub>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="1.0013684946431638"/>
            </div>
            <cos>
              <const value="1.4112978747619978"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="74.91236379933626" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <mul>
              <pi/>
              <time/>
            </mul>
            <mul>
              <const value="1.3532737594188071"/>
              <const value="0.7849044978529081"/>
            </mul>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <adf/>
                              <adf/>
                            </add>
                            <segment/>
                          </add>
                          <sub>
                            <const value="0.16620624971465414"/>
                            <adf/>
                          </sub>
                        </sub>
                      </cos>
                      <sub>
                        <sub>
                          <const value="1.4159596372639005"/>
                          <adf/>
                        </sub>
                        <add>
                          <pi/>
                          <adf/>
                        </add>
                      </sub>
                    </add>
                    <mul>
                      <pi/>
                      <pi/>
                    </mul>
                  </add>
                  <mul>
                    <cos>
                      <pi/>
                    </cos>
                    <pi/>
                  </mul>
                </add>
                <mul>
                  <pi/>
                  <pi/>
                </mul>
              </add>
              <div>
                <add>
                  <cos>
                    <time/>
                  </cos>
                  <cos>
                    <sub>
                      <cos>
                        <cos>
                          <const value="1.3209380037964829"/>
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
                  </cos>
                </add>
                <sub>
                  <sub>
                    <div>
                      <adf/>
                      <time/>
                    </div>
                    <const value="0.8338895030177347"/>
                  </sub>
                  <cos>
                    <segment/>
                  </cos>
                </sub>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="1.0013684946431638"/>
            </div>
            <cos>
              <const value="1.4112978747619978"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="65.88429288480626" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <mul>
              <pi/>
              <time/>
            </mul>
            <mul>
              <const value="1.3532737594188071"/>
              <const value="0.7849044978529081"/>
            </mul>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <add>
                <cos>
                  <const value="0.5012203620113118"/>
                </cos>
                <cos>
                  <sub>
                    <cos>
                      <cos>
                        <cos>
                          <add>
                            <mul>
                              <adf/>
                              <segment/>
                            </mul>
                            <add>
                              <sin>
                                <mul>
                                  <pi/>
                                  <pi/>
                                </mul>
                              </sin>
                              <sin>
                                <mul>
                                  <segment/>
                                  <segment/>
                                </mul>
                              </sin>
                            </add>
                          </add>
                        </cos>
                      </cos>
                    </cos>
                    <div>
                      <div>
                        <const value="1.4159596372639005"/>
                        <const value="1.0013684946431638"/>
                      </div>
                      <const value="0.8210362094344625"/>
                    </div>
                  </sub>
                </cos>
              </add>
              <div>
                <add>
                  <div>
                    <const value="1.4159596372639005"/>
                    <const value="0.8210362094344625"/>
                  </div>
                  <add>
                    <pi/>
                    <const value="1.6625022172705624"/>
                  </add>
                </add>
                <sub>
                  <sub>
                    <div>
                      <adf/>
                      <time/>
                    </div>
                    <const value="0.8338895030177347"/>
                  </sub>
                  <cos>
                    <adf/>
                  </cos>
                </sub>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="1.0013684946431638"/>
            </div>
            <cos>
              <const value="1.4112978747619978"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="65.88031464290727" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <mul>
              <const value="1.3532737594188071"/>
              <const value="0.7849044978529081"/>
            </mul>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <adf/>
                              <adf/>
                            </add>
                            <segment/>
                          </add>
                          <sub>
                            <const value="0.16620624971465414"/>
                            <adf/>
                          </sub>
                        </sub>
                      </cos>
                      <sub>
                        <sub>
                          <const value="1.4159596372639005"/>
                          <adf/>
                        </sub>
                        <add>
                          <cos>
                            <cos>
                              <const value="1.3209380037964829"/>
                            </cos>
                          </cos>
                          <cos>
                            <sub>
                              <div>
                                <adf/>
                                <cos>
                                  <cos>
                                    <cos>
                                      <adf/>
                                    </cos>
                                  </cos>
                                </cos>
                              </div>
                              <mul>
                                <pi/>
                                <adf/>
                              </mul>
                            </sub>
                          </cos>
                        </add>
                      </sub>
                    </add>
                    <mul>
                      <pi/>
                      <pi/>
                    </mul>
                  </add>
                  <mul>
                    <cos>
                      <pi/>
                    </cos>
                    <pi/>
                  </mul>
                </add>
                <mul>
                  <pi/>
                  <pi/>
                </mul>
              </add>
              <div>
                <add>
                  <add>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <adf/>
                            <adf/>
                          </add>
                          <segment/>
                        </add>
                        <sub>
                          <const value="0.16620624971465414"/>
                          <adf/>
                        </sub>
                      </sub>
                    </cos>
                    <sub>
                      <sub>
                        <const value="1.4159596372639005"/>
                        <adf/>
                      </sub>
                      <add>
                        <pi/>
                        <adf/>
                      </add>
                    </sub>
                  </add>
                  <mul>
                    <cos>
                      <const value="0.6199731037606657"/>
                    </cos>
                    <pi/>
                  </mul>
                </add>
                <sub>
                  <sub>
                    <div>
                      <adf/>
                      <time/>
                    </div>
                    <const value="0.8338895030177347"/>
                  </sub>
                  <cos>
                    <segment/>
                  </cos>
                </sub>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="1.0013684946431638"/>
            </div>
            <cos>
              <const value="1.4112978747619978"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
