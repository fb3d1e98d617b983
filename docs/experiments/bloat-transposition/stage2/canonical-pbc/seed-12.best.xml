<genotype version="1" fitness="120.0" generation="14" gait="rolling" sidewinding_index="0.2064">
  <horizontal>
    <cos>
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
            <const value="0.36469720886021406"/>
          </mul>
        </cos>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.6034218508221405"/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="0.5354710933306359" range="1.3829285181658366" threshold="0.5541748085381717"/>
</genotype>
