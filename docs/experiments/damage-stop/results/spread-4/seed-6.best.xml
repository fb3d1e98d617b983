<genotype version="1" fitness="144.87898013015106" generation="24" gait="sidewinding" sidewinding_index="0.9836">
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
        <adf/>
        <sub>
          <adf/>
          <add>
            <pi/>
            <adf/>
          </add>
        </sub>
      </mul>
      <const value="1.5906024618284498"/>
    </mul>
  </vertical>
</genotype>
