<genotype version="1" fitness="110.19784691408383" generation="30" gait="sidewinding" sidewinding_index="0.9945">
  <horizontal>
    <sin>
      <add>
        <time/>
        <add>
          <segment/>
          <time/>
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
              <cos>
                <time/>
              </cos>
            </cos>
            <div>
              <add>
                <adf/>
                <const value="1.0013684946431638"/>
              </add>
              <add>
                <add>
                  <sin>
                    <const value="0.09592059341197912"/>
                  </sin>
                  <sub>
                    <pi/>
                    <segment/>
                  </sub>
                </add>
                <segment/>
              </add>
            </div>
          </sub>
        </cos>
        <sub>
          <div>
            <const value="1.4159596372639005"/>
            <const value="0.8210362094344625"/>
          </div>
          <cos>
            <const value="1.3209380037964829"/>
          </cos>
        </sub>
      </add>
      <adf/>
    </div>
  </vertical>
</genotype>
