<genotype version="1" fitness="125.59493273381723" generation="12" gait="rolling" sidewinding_index="0.8969">
  <horizontal>
    <cos>
      <mul>
        <mul>
          <sin>
            <time/>
          </sin>
          <mul>
            <const value="0.3421299893856342"/>
            <pi/>
          </mul>
        </mul>
        <add>
          <time/>
          <segment/>
        </add>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <pi/>
    </mul>
  </vertical>
</genotype>
