<genotype version="1" fitness="275.2723709245811" generation="28" gait="sidewinding" sidewinding_index="0.9831">
  <horizontal>
    <sin>
      <add>
        <mul>
          <pi/>
          <time/>
        </mul>
        <sub>
          <mul>
            <sub>
              <pi/>
              <const value="1.8972155153142285"/>
            </sub>
            <div>
              <cos>
                <sub>
                  <const value="1.5315894139513773"/>
                  <segment/>
                </sub>
              </cos>
              <pi/>
            </div>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.7306323622997986"/>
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
      <adf/>
    </sin>
  </vertical>
</genotype>
