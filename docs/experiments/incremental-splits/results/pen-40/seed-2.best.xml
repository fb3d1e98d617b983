<genotype version="1" fitness="172.42645755903172" generation="40" gait="rolling" sidewinding_index="0.6732">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <time/>
          <const value="1.8791916927144139"/>
        </mul>
        <sub>
          <pi/>
          <add>
            <const value="1.8174980685724829"/>
            <sub>
              <mul>
                <time/>
                <const value="1.8791916927144139"/>
              </mul>
              <sub>
                <segment/>
                <div>
                  <segment/>
                  <add>
                    <pi/>
                    <time/>
                  </add>
                </div>
              </sub>
            </sub>
          </add>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
