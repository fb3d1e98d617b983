<genotype version="1" fitness="112.75456333603735" generation="13" gait="sidewinding" sidewinding_index="0.9967">
  <horizontal>
    <cos>
      <sub>
        <add>
          <sub>
            <time/>
            <segment/>
          </sub>
          <div>
            <pi/>
            <pi/>
          </div>
        </add>
        <mul>
          <time/>
          <pi/>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <const value="1.8797831716829365"/>
      <adf/>
    </div>
  </vertical>
</genotype>
