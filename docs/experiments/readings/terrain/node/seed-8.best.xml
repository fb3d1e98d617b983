<genotype version="1" fitness="211.92813358594003" generation="23" gait="sidewinding" sidewinding_index="0.9921">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <pi/>
          <add>
            <div>
              <segment/>
              <const value="1.3532737594188071"/>
            </div>
            <sub>
              <time/>
              <time/>
            </sub>
          </add>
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
        <pi/>
      </mul>
      <sub>
        <const value="1.448179168612336"/>
        <pi/>
      </sub>
    </mul>
  </vertical>
</genotype>
