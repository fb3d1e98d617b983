<genotype version="1" fitness="232.98724881859766" generation="20" gait="tumbling" sidewinding_index="0.4164">
  <horizontal>
    <sub>
      <div>
        <add>
          <add>
            <sub>
              <const value="1.6829178524684838"/>
              <time/>
            </sub>
            <sub>
              <sub>
                <div>
                  <time/>
                  <cos>
                    <const value="1.4661089754538856"/>
                  </cos>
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
              <pi/>
              <const value="0.43007535306530875"/>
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
              <const value="1.7306323622997986"/>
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
        <cos>
          <time/>
        </cos>
      </cos>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <const value="1.954964702785816"/>
      <adf/>
    </sub>
  </vertical>
</genotype>
