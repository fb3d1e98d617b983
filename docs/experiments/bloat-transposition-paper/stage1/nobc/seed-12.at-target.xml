<genotype version="1" fitness="100.55635330451918" generation="13" gait="sidewinding" sidewinding_index="0.9777">
  <horizontal>
    <cos>
      <sub>
        <add>
          <time/>
          <const value="1.6497990722921243"/>
        </add>
        <sub>
          <sub>
            <segment/>
            <time/>
          </sub>
          <mul>
            <time/>
            <const value="1.4843151138431525"/>
          </mul>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <adf/>
        <pi/>
      </add>
    </sin>
  </vertical>
</genotype>
