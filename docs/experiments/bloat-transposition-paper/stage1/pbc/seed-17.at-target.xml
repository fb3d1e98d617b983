<genotype version="1" fitness="108.47191273821483" generation="8" gait="rolling" sidewinding_index="0.8798">
  <horizontal>
    <cos>
      <mul>
        <add>
          <const value="0.2812192576141177"/>
          <segment/>
        </add>
        <cos>
          <time/>
        </cos>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <div>
        <segment/>
        <adf/>
      </div>
      <div>
        <pi/>
        <time/>
      </div>
    </div>
  </vertical>
</genotype>
