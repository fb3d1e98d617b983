<genotype version="1" fitness="101.97434929289686" generation="15" gait="sidewinding" sidewinding_index="0.9956">
  <horizontal>
    <cos>
      <add>
        <div>
          <time/>
          <const value="0.5352836186500951"/>
        </div>
        <segment/>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <add>
        <add>
          <segment/>
          <time/>
        </add>
        <const value="0.8273470942750414"/>
      </add>
      <adf/>
    </div>
  </vertical>
</genotype>
