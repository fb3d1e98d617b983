<genotype version="1" fitness="112.15681656172633" generation="39" gait="rolling" sidewinding_index="0.1977">
  <horizontal>
    <mul>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.5016283854145918"/>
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
      <div>
        <sub>
          <pi/>
          <const value="1.7539950350665914"/>
        </sub>
        <adf/>
      </div>
      <pi/>
    </mul>
  </vertical>
  <sensor orientation="-1.054340731998043" range="1.5980145365139682" threshold="0.6509509890258378"/>
</genotype>
