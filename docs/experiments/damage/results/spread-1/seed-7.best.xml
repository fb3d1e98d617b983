<genotype version="1" fitness="278.64450022237776" generation="8" gait="sidewinding" sidewinding_index="0.996">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <time/>
          <add>
            <pi/>
            <pi/>
          </add>
        </mul>
        <mul>
          <const value="0.8570282926191242"/>
          <segment/>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <const value="1.6348598713964249"/>
    </div>
  </vertical>
</genotype>
