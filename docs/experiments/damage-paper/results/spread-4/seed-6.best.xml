<genotype version="1" fitness="140.89744684707017" generation="18" gait="sidewinding" sidewinding_index="0.9599">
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
          <const value="1.3209380037964829"/>
        </cos>
        <cos>
          <pi/>
        </cos>
      </add>
      <adf/>
    </div>
  </vertical>
</genotype>
