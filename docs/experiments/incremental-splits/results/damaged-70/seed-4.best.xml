<genotype version="1" fitness="161.89688100570118" generation="77" gait="sidewinding" sidewinding_index="0.9718">
  <horizontal>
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
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <const value="1.447206219665364"/>
    </div>
  </vertical>
</genotype>
