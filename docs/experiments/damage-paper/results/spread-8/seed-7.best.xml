<genotype version="1" fitness="84.46865398028844" generation="28" gait="rolling" sidewinding_index="0.9968">
  <horizontal>
    <cos>
      <sub>
        <add>
          <sub>
            <div>
              <time/>
              <cos>
                <const value="1.4661089754538856"/>
              </cos>
            </div>
            <segment/>
          </sub>
          <sub>
            <segment/>
            <pi/>
          </sub>
        </add>
        <mul>
          <mul>
            <pi/>
            <const value="1.9582051815939188"/>
          </mul>
          <add>
            <time/>
            <segment/>
          </add>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <add>
        <cos>
          <sub>
            <cos>
              <cos>
                <const value="0.5012203620113118"/>
              </cos>
            </cos>
            <div>
              <const value="1.9712122144631017"/>
              <const value="1.9712122144631017"/>
            </div>
          </sub>
        </cos>
        <sub>
          <cos>
            <cos>
              <const value="1.3597510235346972"/>
            </cos>
          </cos>
          <div>
            <const value="1.4159596372639005"/>
            <const value="1.9712122144631017"/>
          </div>
        </sub>
      </add>
    </mul>
  </vertical>
</genotype>
