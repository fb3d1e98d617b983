<genotype version="1" fitness="139.08903325918268" generation="28" gait="sidewinding" sidewinding_index="0.9602">
  <horizontal>
    <sin>
      <add>
        <time/>
        <add>
          <time/>
          <add>
            <const value="0.8222670566925059"/>
            <add>
              <time/>
              <add>
                <time/>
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
          <cos>
            <cos>
              <mul>
                <pi/>
                <pi/>
              </mul>
            </cos>
          </cos>
        </cos>
        <sub>
          <const value="1.447360879033328"/>
          <cos>
            <const value="1.3209380037964829"/>
          </cos>
        </sub>
      </add>
      <adf/>
    </div>
  </vertical>
</genotype>
