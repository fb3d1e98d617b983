<genotype version="1" fitness="102.22493094841546" generation="19" gait="rolling" sidewinding_index="0.9171">
  <horizontal>
    <cos>
      <mul>
        <add>
          <const value="0.9926000313918564"/>
          <pi/>
        </add>
        <add>
          <time/>
          <segment/>
        </add>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
