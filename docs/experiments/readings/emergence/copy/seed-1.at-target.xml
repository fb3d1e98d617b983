<genotype version="1" fitness="100.84851028319177" generation="24" gait="rolling" sidewinding_index="0.9952">
  <horizontal>
    <div>
      <sin>
        <mul>
          <div>
            <time/>
            <const value="1.9889888966306428"/>
          </div>
          <add>
            <time/>
            <const value="1.4740380351050884"/>
          </add>
        </mul>
      </sin>
      <time/>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <add>
        <cos>
          <mul>
            <adf/>
            <const value="1.4817830256231925"/>
          </mul>
        </cos>
        <pi/>
      </add>
    </mul>
  </vertical>
</genotype>
