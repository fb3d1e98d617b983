<genotype version="1" fitness="87.14530196019292" generation="26" gait="rolling" sidewinding_index="0.9954">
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
