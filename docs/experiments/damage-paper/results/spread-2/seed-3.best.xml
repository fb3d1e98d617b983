<genotype version="1" fitness="273.4533522028948" generation="7" gait="sidewinding" sidewinding_index="0.9967">
  <horizontal>
    <mul>
      <sin>
        <mul>
          <cos>
            <const value="0.8878590428552087"/>
          </cos>
          <add>
            <pi/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <mul>
                        <time/>
                        <pi/>
                      </mul>
                      <add>
                        <segment/>
                        <const value="1.560507062713538"/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </sin>
      <mul>
        <div>
          <const value="1.4370166595814393"/>
          <mul>
            <pi/>
            <segment/>
          </mul>
        </div>
        <segment/>
      </mul>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.7321362775153086"/>
      <adf/>
    </mul>
  </vertical>
</genotype>
