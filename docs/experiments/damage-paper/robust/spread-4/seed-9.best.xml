<genotype version="1" fitness="146.03660498975222" generation="26" gait="sidewinding" sidewinding_index="0.9716">
  <horizontal>
    <cos>
      <add>
        <time/>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <add>
                <pi/>
                <const value="0.8598244837080347"/>
              </add>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <const value="0.43356786281993176"/>
                    <add>
                      <mul>
                        <pi/>
                        <const value="1.9582051815939188"/>
                      </mul>
                      <add>
                        <const value="1.3672247232404586"/>
                        <segment/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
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
            <div>
              <cos>
                <time/>
              </cos>
              <sub>
                <pi/>
                <pi/>
              </sub>
            </div>
            <add>
              <sin>
                <time/>
              </sin>
              <sin>
                <const value="0.30519564470764426"/>
              </sin>
            </add>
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
