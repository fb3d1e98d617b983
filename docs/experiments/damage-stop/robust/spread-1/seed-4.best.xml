<genotype version="1" fitness="208.25866930669994" generation="12" gait="sidewinding" sidewinding_index="0.9843">
  <horizontal>
    <sin>
      <add>
        <time/>
        <add>
          <time/>
          <add>
            <sub>
              <add>
                <mul>
                  <pi/>
                  <time/>
                </mul>
                <mul>
                  <const value="0.5852426829227912"/>
                  <pi/>
                </mul>
              </add>
              <mul>
                <const value="0.7427194345546417"/>
                <segment/>
              </mul>
            </sub>
            <div>
              <cos>
                <cos>
                  <sub>
                    <time/>
                    <pi/>
                  </sub>
                </cos>
              </cos>
              <pi/>
            </div>
          </add>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <const value="0.48364931778747966"/>
    </mul>
  </vertical>
</genotype>
