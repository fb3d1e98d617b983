<genotype version="1" fitness="354.5751447361124" generation="71" gait="tumbling" sidewinding_index="0.8784">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <time/>
          <pi/>
        </mul>
        <sub>
          <sub>
            <const value="1.9761466795121414"/>
            <add>
              <const value="1.8174980685724829"/>
              <sub>
                <mul>
                  <div>
                    <time/>
                    <const value="1.0676202893700495"/>
                  </div>
                  <pi/>
                </mul>
                <sub>
                  <segment/>
                  <div>
                    <segment/>
                    <pi/>
                  </div>
                </sub>
              </sub>
            </add>
          </sub>
          <sin>
            <pi/>
          </sin>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
