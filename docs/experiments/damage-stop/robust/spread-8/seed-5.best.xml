<genotype version="1" fitness="81.97002057006095" generation="28" gait="rolling" sidewinding_index="0.9986">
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
                  <const value="1.4661089754538856"/>
                  <pi/>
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
              <time/>
              <cos>
                <const value="1.4661089754538856"/>
              </cos>
            </div>
          </add>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <const value="0.49499440653429727"/>
    </mul>
  </vertical>
</genotype>
