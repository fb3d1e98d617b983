<genotype version="1" fitness="249.59234143106974" generation="24" gait="tumbling" sidewinding_index="0.9923">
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
</genotype>
