<genotype version="1" fitness="288.2036944531363" generation="68" gait="sidewinding" sidewinding_index="0.9991">
  <horizontal>
    <cos>
      <add>
        <time/>
        <add>
          <time/>
          <add>
            <div>
              <const value="1.8442966865299217"/>
              <segment/>
            </div>
            <add>
              <div>
                <time/>
                <const value="1.0699945537315345"/>
              </div>
              <add>
                <time/>
                <add>
                  <div>
                    <div>
                      <const value="0.3421299893856342"/>
                      <segment/>
                    </div>
                    <const value="0.9727736366136797"/>
                  </div>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <segment/>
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
      <sub>
        <adf/>
        <const value="1.8268496868103974"/>
      </sub>
      <adf/>
    </mul>
  </vertical>
</genotype>
