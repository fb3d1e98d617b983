<genotype version="1" fitness="125.10091622205472" generation="25" gait="tumbling" sidewinding_index="0.8942">
  <horizontal>
    <sin>
      <add>
        <add>
          <add>
            <time/>
            <pi/>
          </add>
          <div>
            <add>
              <time/>
              <segment/>
            </add>
            <const value="1.894588752973193"/>
          </div>
        </add>
        <const value="1.0448089468565906"/>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <div>
        <adf/>
        <pi/>
      </div>
    </sin>
  </vertical>
</genotype>
