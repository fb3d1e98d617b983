<genotype version="1" fitness="170.96544101820703" generation="36" gait="sidewinding" sidewinding_index="0.9864">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <pi/>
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
      <const value="1.427428642879849"/>
      <div>
        <adf/>
        <cos>
          <const value="1.9689629057762017"/>
        </cos>
      </div>
    </mul>
  </vertical>
</genotype>
