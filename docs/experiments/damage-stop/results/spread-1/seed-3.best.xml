<genotype version="1" fitness="211.95109014688603" generation="29" gait="tumbling" sidewinding_index="0.921">
  <horizontal>
    <cos>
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
                    <mul>
                      <segment/>
                      <const value="1.6764045018843998"/>
                    </mul>
                    <sub>
                      <const value="1.4166883060541893"/>
                      <segment/>
                    </sub>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
