<genotype version="1" fitness="120.0" generation="15" gait="rolling" sidewinding_index="0.2354">
  <horizontal>
    <cos>
      <add>
        <add>
          <sub>
            <segment/>
            <const value="1.0673511724334757"/>
          </sub>
          <lrf/>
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
      <const value="1.6034218508221405"/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="0.8240819211619921" range="1.8434288770690372" threshold="0.5877961102254963"/>
</genotype>
