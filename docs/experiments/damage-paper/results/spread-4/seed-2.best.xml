<genotype version="1" fitness="142.01618864732254" generation="15" gait="sidewinding" sidewinding_index="0.9594">
  <horizontal>
    <sin>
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
    </sin>
  </horizontal>
  <vertical>
    <div>
      <add>
        <cos>
          <sub>
            <cos>
              <sub>
                <add>
                  <const value="1.447360879033328"/>
                  <segment/>
                </add>
                <div>
                  <const value="1.4159596372639005"/>
                  <const value="1.8399068597408592"/>
                </div>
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
              <const value="0.6199731037606657"/>
            </cos>
          </cos>
        </sub>
      </add>
      <adf/>
    </div>
  </vertical>
</genotype>
