<genotype version="1" fitness="178.06629055382697" generation="22" gait="sidewinding" sidewinding_index="0.9991">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <sin>
            <const value="1.3532737594188071"/>
          </sin>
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
      <pi/>
    </mul>
  </vertical>
</genotype>
