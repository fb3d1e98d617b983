<genotype version="1" fitness="68.53880251725312" generation="26" gait="rolling" sidewinding_index="0.2906">
  <horizontal>
    <cos>
      <add>
        <div>
          <segment/>
          <const value="1.2357844784280374"/>
        </div>
        <mul>
          <div>
            <time/>
            <pi/>
          </div>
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
  <sensor orientation="-0.2104258728004882" range="1.9767074190996958" threshold="0.020881957819749882"/>
</genotype>
