<genotype version="1" fitness="146.2463736992785" generation="27" gait="sidewinding" sidewinding_index="0.9715">
  <horizontal>
    <cos>
      <sub>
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
        <mul>
          <pi/>
          <const value="1.0579584628062602"/>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <add>
        <add>
          <add>
            <cos>
              <div>
                <const value="1.853679036191442"/>
                <div>
                  <cos>
                    <const value="0.540835036901921"/>
                  </cos>
                  <sin>
                    <segment/>
                  </sin>
                </div>
              </div>
            </cos>
            <add>
              <add>
                <cos>
                  <div>
                    <const value="1.853679036191442"/>
                    <div>
                      <cos>
                        <const value="0.540835036901921"/>
                      </cos>
                      <sub>
                        <time/>
                        <adf/>
                      </sub>
                    </div>
                  </div>
                </cos>
                <add>
                  <add>
                    <pi/>
                    <add>
                      <cos>
                        <const value="0.6243693716398335"/>
                      </cos>
                      <add>
                        <adf/>
                        <mul>
                          <cos>
                            <const value="0.6199731037606657"/>
                          </cos>
                          <pi/>
                        </mul>
                      </add>
                    </add>
                  </add>
                  <mul>
                    <cos>
                      <const value="0.6243693716398335"/>
                    </cos>
                    <pi/>
                  </mul>
                </add>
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
            <const value="0.7585738385353671"/>
          </cos>
          <pi/>
        </mul>
      </add>
    </mul>
  </vertical>
</genotype>
