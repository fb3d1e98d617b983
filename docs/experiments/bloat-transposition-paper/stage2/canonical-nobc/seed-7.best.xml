<genotype version="1" fitness="77.73095412550772" generation="74" gait="rolling" sidewinding_index="0.3442">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <sub>
            <pi/>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
        <pi/>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <add>
        <pi/>
        <sub>
          <segment/>
          <sin>
            <add>
              <const value="1.246896564854939"/>
              <pi/>
            </add>
          </sin>
        </sub>
      </add>
    </mul>
  </vertical>
  <sensor orientation="-1.2035171188915847" range="1.1817607189417783" threshold="0.29750010508818286"/>
</genotype>
