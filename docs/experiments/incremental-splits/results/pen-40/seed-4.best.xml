<genotype version="1" fitness="259.49351563417287" generation="40" gait="rolling" sidewinding_index="0.7964">
  <horizontal>
    <sin>
      <sub>
        <mul>
          <time/>
          <add>
            <pi/>
            <pi/>
          </add>
        </mul>
        <segment/>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <const value="1.447206219665364"/>
    </div>
  </vertical>
</genotype>
