<population size="6">
  <genotype version="1" fitness="144.57385512712176" gait="sidewinding">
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
                  <div>
                    <time/>
                    <time/>
                  </div>
                  <sub>
                    <cos>
                      <add>
                        <cos>
                          <cos>
                            <const value="0.6199731037606657"/>
                          </cos>
                        </cos>
                        <add>
                          <add>
                            <cos>
                              <segment/>
                            </cos>
                            <add>
                              <cos>
                                <const value="0.6243693716398335"/>
                              </cos>
                              <add>
                                <segment/>
                                <time/>
                              </add>
                            </add>
                          </add>
                          <mul>
                            <cos>
                              <cos>
                                <mul>
                                  <time/>
                                  <pi/>
                                </mul>
                              </cos>
                            </cos>
                            <pi/>
                          </mul>
                        </add>
                      </add>
                    </cos>
                    <div>
                      <add>
                        <cos>
                          <sub>
                            <const value="1.447360879033328"/>
                            <cos>
                              <const value="1.3209380037964829"/>
                            </cos>
                          </sub>
                        </cos>
                        <sub>
                          <const value="1.447360879033328"/>
                          <cos>
                            <const value="1.3209380037964829"/>
                          </cos>
                        </sub>
                      </add>
                      <adf/>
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
                <sub>
                  <time/>
                  <adf/>
                </sub>
              </cos>
              <pi/>
            </mul>
          </add>
          <mul>
            <cos>
              <const value="0.6199731037606657"/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="142.71540953721808" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <const value="0.8222670566925059"/>
                <add>
                  <const value="0.8222670566925059"/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <segment/>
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
                <cos>
                  <const value="0.6243693716398335"/>
                </cos>
              </cos>
              <add>
                <cos>
                  <sub>
                    <const value="1.447360879033328"/>
                    <cos>
                      <const value="1.3209380037964829"/>
                    </cos>
                  </sub>
                </cos>
                <sub>
                  <const value="1.447360879033328"/>
                  <cos>
                    <const value="1.3209380037964829"/>
                  </cos>
                </sub>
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
              <const value="0.6199731037606657"/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="141.81672479426058" gait="sidewinding">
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
            <const value="0.6243693716398335"/>
          </cos>
          <sub>
            <cos>
              <cos>
                <cos>
                  <cos>
                    <time/>
                  </cos>
                </cos>
              </cos>
            </cos>
            <adf/>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="141.6756598663038" gait="sidewinding">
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
                  <div>
                    <time/>
                    <time/>
                  </div>
                  <sub>
                    <cos>
                      <add>
                        <cos>
                          <cos>
                            <const value="0.6199731037606657"/>
                          </cos>
                        </cos>
                        <add>
                          <add>
                            <cos>
                              <segment/>
                            </cos>
                            <add>
                              <cos>
                                <const value="0.6243693716398335"/>
                              </cos>
                              <add>
                                <segment/>
                                <time/>
                              </add>
                            </add>
                          </add>
                          <mul>
                            <cos>
                              <cos>
                                <mul>
                                  <time/>
                                  <pi/>
                                </mul>
                              </cos>
                            </cos>
                            <pi/>
                          </mul>
                        </add>
                      </add>
                    </cos>
                    <div>
                      <add>
                        <cos>
                          <sub>
                            <const value="1.447360879033328"/>
                            <cos>
                              <const value="1.3209380037964829"/>
                            </cos>
                          </sub>
                        </cos>
                        <sub>
                          <const value="1.447360879033328"/>
                          <cos>
                            <const value="1.3209380037964829"/>
                          </cos>
                        </sub>
                      </add>
                      <adf/>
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
              <const value="0.6199731037606657"/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="139.08903325918268" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.8222670566925059"/>
              <add>
                <time/>
                <add>
                  <time/>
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
            <cos>
              <const value="0.6199731037606657"/>
            </cos>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="139.08903325918268" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.8222670566925059"/>
              <add>
                <time/>
                <add>
                  <time/>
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
            <const value="1.447360879033328"/>
          </cos>
          <add>
            <add>
              <cos>
                <mul>
                  <time/>
                  <pi/>
                </mul>
              </cos>
              <sub>
                <const value="1.447360879033328"/>
                <cos>
                  <segment/>
                </cos>
              </sub>
            </add>
            <mul>
              <pi/>
              <const value="1.8399068597408592"/>
            </mul>
          </add>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
