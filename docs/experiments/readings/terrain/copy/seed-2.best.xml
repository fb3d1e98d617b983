<genotype version="1" fitness="188.20687395771975" generation="25" gait="sidewinding" sidewinding_index="0.9955">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <mul>
            <segment/>
            <const value="0.19571062172497733"/>
          </mul>
          <segment/>
        </sub>
        <div>
          <time/>
          <cos>
            <const value="1.3532737594188071"/>
          </cos>
        </div>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <sub>
        <pi/>
        <adf/>
      </sub>
    </mul>
  </vertical>
</genotype>
