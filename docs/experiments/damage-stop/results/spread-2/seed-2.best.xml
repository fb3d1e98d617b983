<genotype version="1" fitness="176.33816427441263" generation="29" gait="sidewinding" sidewinding_index="0.9962">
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
      <mul>
        <cos>
          <cos>
            <const value="1.4377883565178167"/>
          </cos>
        </cos>
        <adf/>
      </mul>
      <pi/>
    </mul>
  </vertical>
</genotype>
