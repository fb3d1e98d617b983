<genotype version="1" fitness="120.0" generation="11" gait="rolling" sidewinding_index="0.2915">
  <horizontal>
    <cos>
      <sub>
        <segment/>
        <mul>
          <sub>
            <div>
              <const value="0.09634028404319417"/>
              <const value="1.9439121953533145"/>
            </div>
            <add>
              <segment/>
              <time/>
            </add>
          </sub>
          <add>
            <pi/>
            <pi/>
          </add>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.6034218508221405"/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="-0.06581228786299875" range="1.3496909574747413" threshold="0.651791626882694"/>
</genotype>
