<genotype version="1" fitness="145.61974383591533" generation="29" gait="sidewinding" sidewinding_index="0.9643">
  <horizontal>
    <cos>
      <add>
        <mul>
          <mul>
            <pi/>
            <const value="1.9582051815939188"/>
          </mul>
          <add>
            <mul>
              <pi/>
              <const value="1.9582051815939188"/>
            </mul>
            <time/>
          </add>
        </mul>
        <sub>
          <div>
            <sub>
              <time/>
              <segment/>
            </sub>
            <add>
              <mul>
                <segment/>
                <const value="0.8598244837080347"/>
              </mul>
              <time/>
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
            <add>
              <add>
                <add>
                  <cos>
                    <const value="0.6199731037606657"/>
                  </cos>
                  <add>
                    <add>
                      <cos>
                        <const value="0.6243693716398335"/>
                      </cos>
                      <add>
                        <pi/>
                        <time/>
                      </add>
                    </add>
                    <mul>
                      <adf/>
                      <add>
                        <const value="0.13651135903194"/>
                        <mul>
                          <pi/>
                          <pi/>
                        </mul>
                      </add>
                    </mul>
                  </add>
                </add>
                <mul>
                  <cos>
                    <sin>
                      <sub>
                        <div>
                          <const value="0.03157444846254798"/>
                          <adf/>
                        </div>
                        <mul>
                          <const value="1.4397145790516228"/>
                          <pi/>
                        </mul>
                      </sub>
                    </sin>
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
                <sub>
                  <div>
                    <pi/>
                    <const value="0.4683997975560452"/>
                  </div>
                  <div>
                    <pi/>
                    <adf/>
                  </div>
                </sub>
              </mul>
            </add>
            <mul>
              <segment/>
              <const value="1.8399068597408592"/>
            </mul>
          </add>
        </add>
        <mul>
          <pi/>
          <pi/>
        </mul>
      </add>
    </mul>
  </vertical>
</genotype>
