<genotype version="1" fitness="123.08991558741887" generation="31" gait="sidewinding" sidewinding_index="0.9251">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <pi/>
          <time/>
        </mul>
        <segment/>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
