<genotype version="1" fitness="77.46371730430043" generation="19" gait="rolling" sidewinding_index="0.9977">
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
