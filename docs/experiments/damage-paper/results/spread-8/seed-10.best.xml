<genotype version="1" fitness="68.07880130227386" generation="23" gait="rolling" sidewinding_index="0.9987">
  <horizontal>
    <sin>
      <add>
        <time/>
        <add>
          <const value="0.8222670566925059"/>
          <add>
            <time/>
            <add>
              <time/>
              <cos>
                <const value="0.2308247823297982"/>
              </cos>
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
            <add>
              <mul>
                <sin>
                  <mul>
                    <pi/>
                    <pi/>
                  </mul>
                </sin>
                <sin>
                  <sub>
                    <add>
                      <mul>
                        <sin>
                          <mul>
                            <pi/>
                            <pi/>
                          </mul>
                        </sin>
                        <sin>
                          <sub>
                            <segment/>
                            <adf/>
                          </sub>
                        </sin>
                      </mul>
                      <add>
                        <cos>
                          <sub>
                            <cos>
                              <pi/>
                            </cos>
                            <div>
                              <const value="1.4159596372639005"/>
                              <const value="1.9712122144631017"/>
                            </div>
                          </sub>
                        </cos>
                        <sub>
                          <const value="1.9712122144631017"/>
                          <cos>
                            <cos>
                              <const value="1.3209380037964829"/>
                            </cos>
                          </cos>
                        </sub>
                      </add>
                    </add>
                    <div>
                      <const value="1.4159596372639005"/>
                      <const value="0.8210362094344625"/>
                    </div>
                  </sub>
                </sin>
              </mul>
              <add>
                <sin>
                  <adf/>
                </sin>
                <sin>
                  <adf/>
                </sin>
              </add>
            </add>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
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
      <adf/>
    </div>
  </vertical>
</genotype>
