<genotype version="1" fitness="261.7338807850146" generation="8" gait="tumbling" sidewinding_index="0.82">
  <horizontal>
    <cos>
      <mul>
        <sub>
          <add>
            <time/>
            <add>
              <const value="0.43356786281993176"/>
              <add>
                <const value="0.43356786281993176"/>
                <add>
                  <time/>
                  <add>
                    <mul>
                      <time/>
                      <pi/>
                    </mul>
                    <mul>
                      <const value="0.7427194345546417"/>
                      <segment/>
                    </mul>
                  </add>
                </add>
              </add>
            </add>
          </add>
          <sub>
            <const value="1.5000319533133477"/>
            <time/>
          </sub>
        </sub>
        <cos>
          <sin>
            <sin>
              <const value="1.4543409619774974"/>
            </sin>
          </sin>
        </cos>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <add>
          <pi/>
          <sub>
            <pi/>
            <adf/>
          </sub>
        </add>
        <pi/>
      </add>
    </sin>
  </vertical>
</genotype>
