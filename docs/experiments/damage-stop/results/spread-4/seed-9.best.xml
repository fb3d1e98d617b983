<genotype version="1" fitness="145.76170317545035" generation="29" gait="sidewinding" sidewinding_index="0.9824">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <sub>
            <pi/>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
        <div>
          <segment/>
          <segment/>
        </div>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <adf/>
        <pi/>
      </mul>
      <sub>
        <add>
          <cos>
            <sub>
              <cos>
                <time/>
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
              <time/>
            </cos>
          </sub>
        </add>
        <sin>
          <sub>
            <add>
              <add>
                <cos>
                  <sub>
                    <cos>
                      <cos>
                        <div>
                          <pi/>
                          <adf/>
                        </div>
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
                            <sub>
                              <add>
                                <segment/>
                                <time/>
                              </add>
                              <const value="1.2424763393799887"/>
                            </sub>
                          </sin>
                          <sub>
                            <pi/>
                            <segment/>
                          </sub>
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
                    <const value="1.3209380037964829"/>
                  </cos>
                </sub>
              </add>
              <segment/>
            </add>
            <sin>
              <sub>
                <adf/>
                <pi/>
              </sub>
            </sin>
          </sub>
        </sin>
      </sub>
    </mul>
  </vertical>
</genotype>
