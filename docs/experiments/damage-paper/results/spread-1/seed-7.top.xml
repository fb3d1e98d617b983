<population size="6">
  <genotype version="1" fitness="226.79252824402786" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <mul>
            <mul>
              <pi/>
              <const value="1.9582051815939188"/>
            </mul>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
          <sub>
            <div>
              <sub>
                <add>
                  <pi/>
                  <time/>
                </add>
                <segment/>
              </sub>
              <add>
                <time/>
                <segment/>
              </add>
            </div>
            <sub>
              <time/>
              <segment/>
            </sub>
          </sub>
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
                  <const value="0.6199731037606657"/>
                </cos>
              </cos>
              <add>
                <add>
                  <cos>
                    <const value="0.6243693716398335"/>
                  </cos>
                  <cos>
                    <sub>
                      <add>
                        <cos>
                          <sub>
                            <const value="0.34593822536295327"/>
                            <segment/>
                          </sub>
                        </cos>
                        <sin>
                          <pi/>
                        </sin>
                      </add>
                      <div>
                        <const value="1.4159596372639005"/>
                        <const value="0.8210362094344625"/>
                      </div>
                    </sub>
                  </cos>
                </add>
                <mul>
                  <cos>
                    <const value="0.6199731037606657"/>
                  </cos>
                  <pi/>
                </mul>
              </add>
            </add>
            <mul>
              <adf/>
              <pi/>
            </mul>
          </add>
          <mul>
            <cos>
              <const value="0.6243693716398335"/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="226.59454189172723" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <mul>
            <mul>
              <pi/>
              <const value="1.9582051815939188"/>
            </mul>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
          <sub>
            <div>
              <sub>
                <add>
                  <pi/>
                  <time/>
                </add>
                <segment/>
              </sub>
              <add>
                <time/>
                <segment/>
              </add>
            </div>
            <sub>
              <time/>
              <segment/>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <cos>
              <const value="0.6243693716398335"/>
            </cos>
            <add>
              <cos>
                <cos>
                  <cos>
                    <const value="0.6199731037606657"/>
                  </cos>
                </cos>
              </cos>
              <sub>
                <div>
                  <const value="1.4159596372639005"/>
                  <const value="1.0013684946431638"/>
                </div>
                <cos>
                  <segment/>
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
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="225.10971074283506" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <mul>
            <mul>
              <pi/>
              <const value="1.9582051815939188"/>
            </mul>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
          <sub>
            <div>
              <sub>
                <time/>
                <segment/>
              </sub>
              <add>
                <time/>
                <segment/>
              </add>
            </div>
            <sub>
              <time/>
              <segment/>
            </sub>
          </sub>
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
                <const value="1.4159596372639005"/>
              </cos>
              <add>
                <cos>
                  <sub>
                    <segment/>
                    <segment/>
                  </sub>
                </cos>
                <sub>
                  <div>
                    <const value="1.4159596372639005"/>
                    <const value="0.8210362094344625"/>
                  </div>
                  <cos>
                    <cos>
                      <add>
                        <sub>
                          <time/>
                          <time/>
                        </sub>
                        <adf/>
                      </add>
                    </cos>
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
  <genotype version="1" fitness="224.2314434145743" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <mul>
            <mul>
              <pi/>
              <const value="1.9582051815939188"/>
            </mul>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
          <sub>
            <div>
              <sub>
                <add>
                  <pi/>
                  <time/>
                </add>
                <div>
                  <segment/>
                  <const value="1.6060963414714544"/>
                </div>
              </sub>
              <add>
                <time/>
                <segment/>
              </add>
            </div>
            <sub>
              <time/>
              <segment/>
            </sub>
          </sub>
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
                <cos>
                  <sub>
                    <add>
                      <cos>
                        <sub>
                          <const value="0.34593822536295327"/>
                          <segment/>
                        </sub>
                      </cos>
                      <sin>
                        <pi/>
                      </sin>
                    </add>
                    <div>
                      <const value="1.4159596372639005"/>
                      <sin>
                        <pi/>
                      </sin>
                    </div>
                  </sub>
                </cos>
                <sub>
                  <div>
                    <const value="1.4159596372639005"/>
                    <const value="1.0013684946431638"/>
                  </div>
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
  <genotype version="1" fitness="217.4562303249301" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <mul>
            <mul>
              <pi/>
              <const value="1.9582051815939188"/>
            </mul>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
          <sub>
            <div>
              <sub>
                <add>
                  <pi/>
                  <time/>
                </add>
                <segment/>
              </sub>
              <add>
                <time/>
                <segment/>
              </add>
            </div>
            <sub>
              <time/>
              <segment/>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <cos>
              <cos>
                <const value="0.6199731037606657"/>
              </cos>
            </cos>
            <add>
              <add>
                <cos>
                  <const value="0.6243693716398335"/>
                </cos>
                <cos>
                  <sub>
                    <add>
                      <cos>
                        <sub>
                          <const value="0.34593822536295327"/>
                          <segment/>
                        </sub>
                      </cos>
                      <sin>
                        <pi/>
                      </sin>
                    </add>
                    <div>
                      <const value="1.4159596372639005"/>
                      <const value="0.8210362094344625"/>
                    </div>
                  </sub>
                </cos>
              </add>
              <mul>
                <cos>
                  <const value="0.6199731037606657"/>
                </cos>
                <pi/>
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
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="217.28877804157537" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <mul>
            <mul>
              <pi/>
              <const value="1.9582051815939188"/>
            </mul>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
          <sub>
            <div>
              <sub>
                <add>
                  <pi/>
                  <time/>
                </add>
                <div>
                  <segment/>
                  <const value="1.6060963414714544"/>
                </div>
              </sub>
              <add>
                <time/>
                <segment/>
              </add>
            </div>
            <sub>
              <time/>
              <segment/>
            </sub>
          </sub>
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
                <cos>
                  <sub>
                    <add>
                      <cos>
                        <sub>
                          <const value="0.34593822536295327"/>
                          <segment/>
                        </sub>
                      </cos>
                      <sin>
                        <pi/>
                      </sin>
                    </add>
                    <div>
                      <const value="1.4159596372639005"/>
                      <sin>
                        <pi/>
                      </sin>
                    </div>
                  </sub>
                </cos>
                <sub>
                  <div>
                    <const value="1.4159596372639005"/>
                    <const value="1.0013684946431638"/>
                  </div>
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
              <cos>
                <const value="0.6199731037606657"/>
              </cos>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
</population>
