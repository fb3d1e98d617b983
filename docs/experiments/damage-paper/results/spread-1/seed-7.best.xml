<genotype version="1" fitness="226.79252824402786" generation="13" gait="sidewinding" sidewinding_index="0.9952">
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
