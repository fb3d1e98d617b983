<genotype version="1" fitness="274.9999772259325" generation="7" gait="tumbling" sidewinding_index="0.9805">
  <horizontal>
    <sin>
      <sub>
        <div>
          <add>
            <sub>
              <time/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </add>
          <const value="1.785019314716289"/>
        </div>
        <sub>
          <pi/>
          <time/>
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <adf/>
    </sin>
  </vertical>
</genotype>
