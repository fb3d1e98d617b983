<genotype version="1" fitness="178.1618664377039" generation="78" gait="tumbling" sidewinding_index="0.999">
  <horizontal>
    <cos>
      <add>
        <time/>
        <sub>
          <time/>
          <sub>
            <cos>
              <const value="1.727450663787129"/>
            </cos>
            <div>
              <segment/>
              <const value="1.8161223255155075"/>
            </div>
          </sub>
        </sub>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <adf/>
    </sin>
  </vertical>
</genotype>
