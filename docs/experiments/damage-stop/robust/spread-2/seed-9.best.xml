<genotype version="1" fitness="258.57829061247645" generation="18" gait="tumbling" sidewinding_index="0.9271">
  <horizontal>
    <sin>
      <add>
        <mul>
          <time/>
          <pi/>
        </mul>
        <sub>
          <mul>
            <sub>
              <mul>
                <sub>
                  <const value="0.3345102726911442"/>
                  <const value="0.04574165068071245"/>
                </sub>
                <div>
                  <segment/>
                  <const value="1.4708436153728903"/>
                </div>
              </mul>
              <sub>
                <div>
                  <segment/>
                  <const value="1.4708436153728903"/>
                </div>
                <sub>
                  <time/>
                  <sub>
                    <time/>
                    <segment/>
                  </sub>
                </sub>
              </sub>
            </sub>
            <div>
              <cos>
                <const value="1.0913356688191762"/>
              </cos>
              <pi/>
            </div>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.4708436153728903"/>
            </div>
            <sub>
              <time/>
              <const value="1.8972155153142285"/>
            </sub>
          </sub>
        </sub>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <adf/>
        <pi/>
      </sub>
    </sin>
  </vertical>
</genotype>
