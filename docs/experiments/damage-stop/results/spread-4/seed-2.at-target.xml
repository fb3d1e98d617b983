<genotype version="1" fitness="131.83563869578103" generation="2" gait="sidewinding" sidewinding_index="0.9872">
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
      <adf/>
      <pi/>
    </mul>
  </vertical>
</genotype>
