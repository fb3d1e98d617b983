<genotype version="1" fitness="167.20304089435257" generation="36" gait="sidewinding" sidewinding_index="0.9791">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <sub>
            <add>
              <const value="1.7490037968956014"/>
              <const value="1.7901278611668157"/>
            </add>
            <const value="0.3064394157996091"/>
          </sub>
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
        <add>
          <pi/>
          <time/>
        </add>
      </mul>
      <div>
        <pi/>
        <sub>
          <time/>
          <div>
            <const value="0.46755691440365466"/>
            <sub>
              <time/>
              <div>
                <adf/>
                <time/>
              </div>
            </sub>
          </div>
        </sub>
      </div>
    </mul>
  </vertical>
</genotype>
