<genotype version="1" fitness="120.0" generation="40" gait="rolling" sidewinding_index="0.2324">
  <horizontal>
    <cos>
      <add>
        <add>
          <segment/>
          <pi/>
        </add>
        <div>
          <mul>
            <time/>
            <const value="0.7196207205037877"/>
          </mul>
          <mul>
            <const value="0.741435601076345"/>
            <const value="0.15634177638391544"/>
          </mul>
        </div>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.7015510328159882"/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="-1.4831792049642207" range="1.8833097883447165" threshold="0.3104197286129685"/>
</genotype>
