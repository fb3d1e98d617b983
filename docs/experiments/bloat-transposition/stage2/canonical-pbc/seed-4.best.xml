<genotype version="1" fitness="120.0" generation="20" gait="rolling" sidewinding_index="0.1433">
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
                <const value="1.5842742235135372"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
          <cos>
            <const value="0.5151291376797171"/>
          </cos>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <mul>
        <time/>
        <const value="1.7284897790516849"/>
      </mul>
      <adf/>
    </div>
  </vertical>
  <sensor orientation="-1.3168424679790638" range="1.074016779492796" threshold="0.10380932953120015"/>
</genotype>
