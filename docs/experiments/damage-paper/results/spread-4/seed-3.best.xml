<genotype version="1" fitness="142.648158723452" generation="26" gait="sidewinding" sidewinding_index="0.9726">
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
