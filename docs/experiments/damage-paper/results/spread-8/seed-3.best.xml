<genotype version="1" fitness="86.86780294277906" generation="25" gait="rolling" sidewinding_index="0.9974">
  <horizontal>
    <sin>
      <add>
        <time/>
        <add>
          <time/>
          <add>
            <const value="1.0584966889173428"/>
            <add>
              <time/>
              <add>
                <time/>
                <pi/>
              </add>
            </add>
          </add>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <add>
        <mul>
          <cos>
            <cos>
              <const value="1.3597510235346972"/>
            </cos>
          </cos>
          <add>
            <const value="0.6199731037606657"/>
            <time/>
          </add>
        </mul>
        <add>
          <const value="0.6199731037606657"/>
          <time/>
        </add>
      </add>
      <adf/>
    </div>
  </vertical>
</genotype>
