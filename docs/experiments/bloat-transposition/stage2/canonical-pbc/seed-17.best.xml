<genotype version="1" fitness="120.0" generation="15" gait="rolling" sidewinding_index="0.1968">
  <horizontal>
    <cos>
      <sub>
        <time/>
        <sub>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
                <sub>
                  <segment/>
                  <mul>
                    <sub>
                      <segment/>
                      <time/>
                    </sub>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                  </mul>
                </sub>
                <segment/>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
          <cos>
            <mul>
              <const value="1.4996938619265334"/>
              <const value="1.9439121953533145"/>
            </mul>
          </cos>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <const value="0.6131528213810633"/>
      <adf/>
    </div>
  </vertical>
  <sensor orientation="1.1363939691226248" range="0.5083897307673599" threshold="0.029455252652700003"/>
</genotype>
