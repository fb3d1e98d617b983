<genotype version="1" fitness="150.27284216448388" generation="55" gait="rolling" sidewinding_index="0.9623">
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
          <add>
            <const value="0.3153756939178689"/>
            <pi/>
          </add>
          <add>
            <const value="1.8759183204020633"/>
            <segment/>
          </add>
        </add>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <div>
        <adf/>
        <const value="1.9731065625718316"/>
      </div>
    </sin>
  </vertical>
</genotype>
