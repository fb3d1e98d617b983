<genotype version="1" fitness="74.40699131909008" generation="50" gait="rolling" sidewinding_index="0.3454">
  <horizontal>
    <cos>
      <add>
        <div>
          <segment/>
          <const value="1.3395410855853527"/>
        </div>
        <mul>
          <pi/>
          <time/>
        </mul>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <lrf/>
        <adf/>
      </add>
    </sin>
  </vertical>
  <sensor orientation="0.40575171415620526" range="1.5563549785291257" threshold="0.4668692729410458"/>
</genotype>
