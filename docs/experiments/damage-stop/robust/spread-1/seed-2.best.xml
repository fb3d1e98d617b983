<genotype version="1" fitness="207.7818616147484" generation="23" gait="tumbling" sidewinding_index="0.7021">
  <horizontal>
    <sub>
      <div>
        <add>
          <add>
            <sub>
              <time/>
              <const value="1.8972155153142285"/>
            </sub>
            <sub>
              <sub>
                <div>
                  <segment/>
                  <const value="1.7306323622997986"/>
                </div>
                <segment/>
              </sub>
              <sin>
                <add>
                  <time/>
                  <add>
                    <segment/>
                    <time/>
                  </add>
                </add>
              </sin>
            </sub>
          </add>
          <mul>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
            <add>
              <const value="0.6986665603419586"/>
              <time/>
            </add>
          </mul>
        </add>
        <cos>
          <sub>
            <div>
              <segment/>
              <const value="1.782254574746251"/>
            </div>
            <add>
              <mul>
                <const value="1.9581104448851177"/>
                <time/>
              </mul>
              <sub>
                <time/>
                <pi/>
              </sub>
            </add>
          </sub>
        </cos>
      </div>
      <cos>
        <const value="1.4661089754538856"/>
      </cos>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <add>
        <adf/>
        <segment/>
      </add>
      <segment/>
    </sub>
  </vertical>
</genotype>
