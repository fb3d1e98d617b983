<genotype version="1" fitness="74.47221146490632" generation="25" gait="rolling" sidewinding_index="0.9937">
  <horizontal>
    <sin>
      <add>
        <time/>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.43301671376057826"/>
              <time/>
            </add>
          </add>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <time/>
      <adf/>
    </div>
  </vertical>
</genotype>
