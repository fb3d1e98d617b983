<genotype version="1" fitness="132.4570738963629" generation="3" gait="sidewinding" sidewinding_index="0.9979">
  <horizontal>
    <cos>
      <sub>
        <div>
          <add>
            <const value="1.240654286026668"/>
            <const value="1.7915246492302417"/>
          </add>
          <sin>
            <const value="1.118527779088292"/>
          </sin>
        </div>
        <add>
          <add>
            <time/>
            <time/>
          </add>
          <add>
            <time/>
            <segment/>
          </add>
        </add>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <div>
        <pi/>
        <adf/>
      </div>
      <div>
        <pi/>
        <pi/>
      </div>
    </mul>
  </vertical>
</genotype>
