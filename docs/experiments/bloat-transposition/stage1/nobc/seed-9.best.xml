<genotype version="1" fitness="123.24143840399385" generation="5" gait="sidewinding" sidewinding_index="0.8793">
  <horizontal>
    <sin>
      <sub>
        <sub>
          <segment/>
          <time/>
        </sub>
        <mul>
          <pi/>
          <time/>
        </mul>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <add>
      <const value="0.07564440692963026"/>
      <adf/>
    </add>
  </vertical>
</genotype>
