<genotype version="1" fitness="99.41345671458954" generation="29" gait="rolling" sidewinding_index="0.9935">
  <horizontal>
    <sin>
      <add>
        <sub>
          <sub>
            <sub>
              <const value="1.49307710453869"/>
              <cos>
                <sub>
                  <add>
                    <pi/>
                    <time/>
                  </add>
                  <time/>
                </sub>
              </cos>
            </sub>
            <add>
              <add>
                <pi/>
                <const value="0.16536206307303236"/>
              </add>
              <time/>
            </add>
          </sub>
          <mul>
            <pi/>
            <time/>
          </mul>
        </sub>
        <div>
          <cos>
            <div>
              <cos>
                <div>
                  <const value="0.3049243478724877"/>
                  <cos>
                    <div>
                      <add>
                        <add>
                          <time/>
                          <pi/>
                        </add>
                        <time/>
                      </add>
                      <add>
                        <const value="1.6186654580615076"/>
                        <const value="1.4894841643685868"/>
                      </add>
                    </div>
                  </cos>
                </div>
              </cos>
              <add>
                <const value="1.6186654580615076"/>
                <const value="1.2391567975227213"/>
              </add>
            </div>
          </cos>
          <add>
            <const value="1.6186654580615076"/>
            <const value="1.4894841643685868"/>
          </add>
        </div>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <add>
      <sub>
        <cos>
          <sub>
            <sin>
              <pi/>
            </sin>
            <div>
              <pi/>
              <segment/>
            </div>
          </sub>
        </cos>
        <cos>
          <div>
            <time/>
            <const value="0.04843233291621574"/>
          </div>
        </cos>
      </sub>
      <mul>
        <adf/>
        <sin>
          <cos>
            <pi/>
          </cos>
        </sin>
      </mul>
    </add>
  </vertical>
</genotype>
