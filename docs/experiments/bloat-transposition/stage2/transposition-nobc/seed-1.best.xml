<genotype version="1" fitness="119.13532070771095" generation="70" gait="rolling" sidewinding_index="0.3082">
  <horizontal>
    <mul>
      <sub>
        <segment/>
        <cos>
          <pi/>
        </cos>
      </sub>
      <sin>
        <add>
          <add>
            <time/>
            <time/>
          </add>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <div>
                <pi/>
                <const value="0.1528751303563578"/>
              </div>
            </add>
          </add>
        </add>
      </sin>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.755843370929393"/>
      <div>
        <time/>
        <adf/>
      </div>
    </mul>
  </vertical>
  <sensor orientation="-0.14609068878400588" range="0.9211856341391265" threshold="0.5350524159629517"/>
</genotype>
