<genotype version="1" fitness="100.79133359256303" generation="14" gait="sidewinding" sidewinding_index="0.9438">
  <horizontal>
    <cos>
      <add>
        <add>
          <sub>
            <segment/>
            <const value="1.2859184826398777"/>
          </sub>
          <time/>
        </add>
        <mul>
          <time/>
          <const value="1.5268845918158827"/>
        </mul>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
