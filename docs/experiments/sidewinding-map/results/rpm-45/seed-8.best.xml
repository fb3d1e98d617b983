<genotype version="1" fitness="268.93223681568605" generation="68" gait="rolling" sidewinding_index="0.9971">
  <horizontal>
    <cos>
      <sub>
        <add>
          <sub>
            <const value="0.3928118299164287"/>
            <time/>
          </sub>
          <sub>
            <add>
              <sub>
                <const value="1.6829178524684838"/>
                <time/>
              </sub>
              <sub>
                <add>
                  <sub>
                    <const value="1.6829178524684838"/>
                    <time/>
                  </sub>
                  <sub>
                    <add>
                      <sub>
                        <const value="0.3928118299164287"/>
                        <time/>
                      </sub>
                      <sub>
                        <segment/>
                        <time/>
                      </sub>
                    </add>
                    <add>
                      <segment/>
                      <segment/>
                    </add>
                  </sub>
                </add>
                <add>
                  <segment/>
                  <segment/>
                </add>
              </sub>
            </add>
            <mul>
              <const value="1.3532737594188071"/>
              <const value="0.5909686020937677"/>
            </mul>
          </sub>
        </add>
        <mul>
          <const value="1.3532737594188071"/>
          <const value="0.5909686020937677"/>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <cos>
        <div>
          <segment/>
          <segment/>
        </div>
      </cos>
      <adf/>
    </mul>
  </vertical>
</genotype>
