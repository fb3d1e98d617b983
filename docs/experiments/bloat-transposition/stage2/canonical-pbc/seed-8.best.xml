<genotype version="1" fitness="120.0" generation="69" gait="rolling" sidewinding_index="0.2531">
  <horizontal>
    <cos>
      <sub>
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
        <mul>
          <time/>
          <pi/>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <mul>
        <pi/>
        <sub>
          <time/>
          <lrf/>
        </sub>
      </mul>
      <adf/>
    </div>
  </vertical>
  <sensor orientation="1.495574891624392" range="1.943075848497545" threshold="0.15791397073252306"/>
</genotype>
