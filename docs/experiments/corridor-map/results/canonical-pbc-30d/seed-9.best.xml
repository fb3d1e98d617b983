<genotype version="1" fitness="75.99463840827354" generation="0" gait="tumbling" sidewinding_index="0.5095">
  <horizontal>
    <cos>
      <add>
        <div>
          <segment/>
          <const value="1.8067916485164015"/>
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
      <adf/>
    </sin>
  </vertical>
  <sensor orientation="1.1631721791898868" range="0.6449526972663552" threshold="0.4737114493070652"/>
</genotype>
