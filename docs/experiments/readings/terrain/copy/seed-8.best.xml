<genotype version="1" fitness="164.88252649152093" generation="30" gait="sidewinding" sidewinding_index="0.9714">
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
      <sub>
        <time/>
        <div>
          <adf/>
          <const value="0.5666900399913231"/>
        </div>
      </sub>
    </mul>
  </vertical>
</genotype>
