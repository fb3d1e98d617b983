<genotype version="1" fitness="120.38204774968797" generation="30" gait="sidewinding" sidewinding_index="0.9195">
  <horizontal>
    <mul>
      <const value="1.1055795736728402"/>
      <cos>
        <add>
          <add>
            <sub>
              <time/>
              <segment/>
            </sub>
            <time/>
          </add>
          <time/>
        </add>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <sub>
      <adf/>
      <sub>
        <pi/>
        <pi/>
      </sub>
    </sub>
  </vertical>
</genotype>
