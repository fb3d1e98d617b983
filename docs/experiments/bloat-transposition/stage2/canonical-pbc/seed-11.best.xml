<genotype version="1" fitness="120.0" generation="23" gait="rolling" sidewinding_index="0.2003">
  <horizontal>
    <cos>
      <sub>
        <time/>
        <sub>
          <sub>
            <sub>
              <const value="1.7030937867807154"/>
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
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <cos>
        <lrf/>
      </cos>
      <adf/>
    </div>
  </vertical>
  <sensor orientation="-1.4806671488548195" range="1.7304163148201812" threshold="0.36787740406302505"/>
</genotype>
