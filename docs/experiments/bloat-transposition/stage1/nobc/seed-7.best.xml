<genotype version="1" fitness="116.4043497776275" generation="10" gait="rolling" sidewinding_index="0.8814">
  <horizontal>
    <cos>
      <mul>
        <cos>
          <sub>
            <pi/>
            <time/>
          </sub>
        </cos>
        <add>
          <time/>
          <segment/>
        </add>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <div>
        <adf/>
        <const value="1.6257108375054663"/>
      </div>
    </sin>
  </vertical>
</genotype>
