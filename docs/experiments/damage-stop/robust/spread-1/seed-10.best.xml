<genotype version="1" fitness="200.22821755297446" generation="20" gait="tumbling" sidewinding_index="0.8921">
  <horizontal>
    <sub>
      <div>
        <add>
          <add>
            <sub>
              <div>
                <time/>
                <pi/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
            <sub>
              <const value="0.3382930349140394"/>
              <const value="0.33911884175433005"/>
            </sub>
          </add>
          <mul>
            <div>
              <pi/>
              <const value="0.43007535306530875"/>
            </div>
            <add>
              <add>
                <mul>
                  <pi/>
                  <time/>
                </mul>
                <sub>
                  <time/>
                  <const value="1.8972155153142285"/>
                </sub>
              </add>
              <mul>
                <pi/>
                <const value="0.563630554751513"/>
              </mul>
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
                <const value="1.8972155153142285"/>
              </sub>
            </add>
          </sub>
        </cos>
      </div>
      <cos>
        <cos>
          <const value="1.3532737594188071"/>
        </cos>
      </cos>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <const value="0.5865597836000342"/>
      <adf/>
    </sub>
  </vertical>
</genotype>
