<genotype version="1" fitness="124.17594422979066" generation="13" gait="rolling" sidewinding_index="0.9989">
  <horizontal>
    <cos>
      <mul>
        <sub>
          <segment/>
          <div>
            <sub>
              <add>
                <time/>
                <segment/>
              </add>
              <div>
                <time/>
                <pi/>
              </div>
            </sub>
            <add>
              <pi/>
              <sin>
                <sin>
                  <const value="0.36686499311717324"/>
                </sin>
              </sin>
            </add>
          </div>
        </sub>
        <mul>
          <const value="1.4493276372711255"/>
          <pi/>
        </mul>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
