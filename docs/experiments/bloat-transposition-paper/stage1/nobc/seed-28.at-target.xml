<genotype version="1" fitness="118.08463550139741" generation="36" gait="rolling" sidewinding_index="0.9914">
  <horizontal>
    <cos>
      <add>
        <sub>
          <add>
            <sub>
              <add>
                <sub>
                  <segment/>
                  <time/>
                </sub>
                <const value="1.431519775749023"/>
              </add>
              <time/>
            </sub>
            <const value="1.431519775749023"/>
          </add>
          <time/>
        </sub>
        <const value="1.431519775749023"/>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <div>
        <mul>
          <time/>
          <segment/>
        </mul>
        <sin>
          <segment/>
        </sin>
      </div>
      <time/>
    </mul>
  </vertical>
</genotype>
