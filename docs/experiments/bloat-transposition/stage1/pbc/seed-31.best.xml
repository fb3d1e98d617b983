<genotype version="1" fitness="237.6585800705732" generation="8" gait="sidewinding" sidewinding_index="0.9953">
  <horizontal>
    <cos>
      <sub>
        <time/>
        <sub>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <sub>
              <sub>
                <segment/>
                <mul>
                  <sub>
                    <segment/>
                    <time/>
                  </sub>
                  <add>
                    <pi/>
                    <pi/>
                  </add>
                </mul>
              </sub>
              <segment/>
            </sub>
          </sub>
          <cos>
            <mul>
              <const value="1.4996938619265334"/>
              <const value="1.9439121953533145"/>
            </mul>
          </cos>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <mul>
        <sub>
          <pi/>
          <const value="0.514688913576739"/>
        </sub>
        <sin>
          <div>
            <pi/>
            <const value="0.5194619713090063"/>
          </div>
        </sin>
      </mul>
      <adf/>
    </div>
  </vertical>
</genotype>
