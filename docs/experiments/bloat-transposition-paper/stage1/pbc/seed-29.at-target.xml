<genotype version="1" fitness="104.95187252768993" generation="9" gait="rolling" sidewinding_index="0.9722">
  <horizontal>
    <div>
      <cos>
        <mul>
          <pi/>
          <time/>
        </mul>
      </cos>
      <sin>
        <add>
          <segment/>
          <const value="0.8580253737024943"/>
        </add>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <sub>
        <sin>
          <const value="0.630968171856477"/>
        </sin>
        <sin>
          <add>
            <pi/>
            <const value="1.8675300977410814"/>
          </add>
        </sin>
      </sub>
    </div>
  </vertical>
</genotype>
