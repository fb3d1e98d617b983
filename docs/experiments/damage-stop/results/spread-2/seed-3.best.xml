<genotype version="1" fitness="238.38365234006278" generation="24" gait="tumbling" sidewinding_index="0.9673">
  <horizontal>
    <mul>
      <sin>
        <mul>
          <cos>
            <const value="0.8878590428552087"/>
          </cos>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <time/>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </sin>
      <sin>
        <const value="1.750836083830508"/>
      </sin>
    </mul>
  </horizontal>
  <vertical>
    <sin>
      <div>
        <adf/>
        <const value="1.0408134809630416"/>
      </div>
    </sin>
  </vertical>
</genotype>
