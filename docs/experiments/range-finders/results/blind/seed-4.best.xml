<genotype version="1" fitness="120.0" generation="16" gait="rolling" sidewinding_index="0.2132">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <div>
            <const value="0.15634177638391544"/>
            <const value="0.5016283854145918"/>
          </div>
          <add>
            <segment/>
            <time/>
          </add>
        </sub>
        <mul>
          <pi/>
          <mul>
            <time/>
            <const value="1.7996308579690568"/>
          </mul>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.3490364288862011"/>
      <adf/>
    </mul>
  </vertical>
</genotype>
