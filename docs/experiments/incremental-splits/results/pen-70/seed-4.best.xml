<genotype version="1" fitness="326.4666803380939" generation="70" gait="sidewinding" sidewinding_index="0.9918">
  <horizontal>
    <sin>
      <add>
        <pi/>
        <sin>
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
        </sin>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <cos>
        <const value="0.8763484949358864"/>
      </cos>
    </mul>
  </vertical>
</genotype>
