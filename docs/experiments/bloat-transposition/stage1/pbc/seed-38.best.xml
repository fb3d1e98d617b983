<genotype version="1" fitness="173.65376195607826" generation="9" gait="sidewinding" sidewinding_index="0.9903">
  <horizontal>
    <mul>
      <cos>
        <sub>
          <sub>
            <div>
              <const value="0.09634028404319417"/>
              <const value="0.5016283854145918"/>
            </div>
            <add>
              <segment/>
              <time/>
            </add>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
      <segment/>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.6034218508221405"/>
      <adf/>
    </mul>
  </vertical>
</genotype>
