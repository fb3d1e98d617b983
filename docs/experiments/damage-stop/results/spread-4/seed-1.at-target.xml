<genotype version="1" fitness="122.56094576096257" generation="18" gait="sidewinding" sidewinding_index="0.9279">
  <horizontal>
    <cos>
      <sub>
        <add>
          <time/>
          <add>
            <segment/>
            <time/>
          </add>
        </add>
        <sub>
          <sub>
            <sub>
              <cos>
                <const value="1.1961570131872994"/>
              </cos>
              <time/>
            </sub>
            <time/>
          </sub>
          <time/>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <cos>
          <sin>
            <const value="0.8210362094344625"/>
          </sin>
        </cos>
        <div>
          <add>
            <cos>
              <sub>
                <cos>
                  <cos>
                    <const value="0.9860013139351762"/>
                  </cos>
                </cos>
                <div>
                  <mul>
                    <const value="0.7208784097343348"/>
                    <time/>
                  </mul>
                  <adf/>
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
      </mul>
      <sub>
        <adf/>
        <time/>
      </sub>
    </mul>
  </vertical>
</genotype>
