<genotype version="1" fitness="205.9427097079559" generation="27" gait="sidewinding" sidewinding_index="0.9976">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <mul>
            <const value="0.1171200192610875"/>
            <segment/>
          </mul>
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
        <const value="1.1640451431084056"/>
        <adf/>
      </mul>
      <sub>
        <add>
          <adf/>
          <pi/>
        </add>
        <sin>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
        </sin>
      </sub>
    </mul>
  </vertical>
</genotype>
