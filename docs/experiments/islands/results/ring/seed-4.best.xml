<genotype version="1" fitness="260.6708011348361" generation="72" gait="rolling" sidewinding_index="0.9935">
  <horizontal>
    <cos>
      <add>
        <sub>
          <const value="1.128762967101128"/>
          <const value="1.9073249567251005"/>
        </sub>
        <add>
          <sub>
            <pi/>
            <time/>
          </sub>
          <add>
            <sub>
              <pi/>
              <const value="1.7012679669127628"/>
            </sub>
            <add>
              <sub>
                <pi/>
                <time/>
              </sub>
              <add>
                <sub>
                  <add>
                    <segment/>
                    <time/>
                  </add>
                  <sub>
                    <pi/>
                    <segment/>
                  </sub>
                </sub>
                <add>
                  <sub>
                    <pi/>
                    <time/>
                  </sub>
                  <add>
                    <sub>
                      <pi/>
                      <add>
                        <const value="0.024341596573020485"/>
                        <time/>
                      </add>
                    </sub>
                    <add>
                      <sub>
                        <pi/>
                        <time/>
                      </sub>
                      <add>
                        <segment/>
                        <const value="0.4612912521715544"/>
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
      <const value="0.3874325764226312"/>
      <adf/>
    </mul>
  </vertical>
</genotype>
