<genotype version="1" fitness="119.01773927513847" generation="5" gait="sidewinding" sidewinding_index="0.9345">
  <horizontal>
    <sin>
      <sub>
        <mul>
          <pi/>
          <time/>
        </mul>
        <segment/>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
