<genotype version="1" fitness="309.41253859473585" generation="19" gait="sidewinding" sidewinding_index="0.9841">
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
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <add>
                    <mul>
                      <segment/>
                      <const value="0.8598244837080347"/>
                    </mul>
                    <time/>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </sin>
      <mul>
        <div>
          <const value="1.560507062713538"/>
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
      <const value="1.5897498693053482"/>
      <adf/>
    </mul>
  </vertical>
</genotype>
