<genotype version="1" fitness="100.1319498751942" generation="14" gait="sidewinding" sidewinding_index="0.8647">
  <horizontal>
    <div>
      <pi/>
      <sin>
        <mul>
          <add>
            <time/>
            <segment/>
          </add>
          <add>
            <pi/>
            <const value="1.940138296805287"/>
          </add>
        </mul>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <div>
      <mul>
        <adf/>
        <segment/>
      </mul>
      <time/>
    </div>
  </vertical>
</genotype>
