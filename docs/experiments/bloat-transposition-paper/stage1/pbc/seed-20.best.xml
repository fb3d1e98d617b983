<genotype version="1" fitness="141.78216875724607" generation="3" gait="sidewinding" sidewinding_index="0.9993">
  <horizontal>
    <sin>
      <sub>
        <sub>
          <const value="1.133777460854665"/>
          <segment/>
        </sub>
        <mul>
          <time/>
          <pi/>
        </mul>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <segment/>
      <adf/>
    </mul>
  </vertical>
</genotype>
