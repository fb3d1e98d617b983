<genotype version="1" fitness="89.15224444218529" generation="29" gait="rolling" sidewinding_index="0.9838">
  <horizontal>
    <sin>
      <add>
        <time/>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="1.994979533237354"/>
              <add>
                <time/>
                <cos>
                  <div>
                    <const value="1.8046138470157176"/>
                    <segment/>
                  </div>
                </cos>
              </add>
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
            <cos>
              <sub>
                <time/>
                <pi/>
              </sub>
            </cos>
            <div>
              <const value="1.4159596372639005"/>
              <const value="1.9712122144631017"/>
            </div>
          </sub>
        </cos>
        <sub>
          <const value="1.447360879033328"/>
          <cos>
            <cos>
              <sub>
                <cos>
                  <add>
                    <adf/>
                    <segment/>
                  </add>
                </cos>
                <sin>
                  <sin>
                    <segment/>
                  </sin>
                </sin>
              </sub>
            </cos>
          </cos>
        </sub>
      </add>
      <adf/>
    </div>
  </vertical>
</genotype>
