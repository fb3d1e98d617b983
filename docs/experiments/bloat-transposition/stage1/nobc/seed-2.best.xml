<genotype version="1" fitness="114.17015918850007" generation="9" gait="sidewinding" sidewinding_index="0.939">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <time/>
          <const value="1.8791916927144139"/>
        </mul>
        <sub>
          <segment/>
          <time/>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
