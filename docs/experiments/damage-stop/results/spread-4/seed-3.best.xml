<genotype version="1" fitness="136.29997593756124" generation="24" gait="sidewinding" sidewinding_index="0.9797">
  <horizontal>
    <sin>
      <add>
        <time/>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <segment/>
            <pi/>
          </sub>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <const value="0.27705780845239425"/>
    </div>
  </vertical>
</genotype>
