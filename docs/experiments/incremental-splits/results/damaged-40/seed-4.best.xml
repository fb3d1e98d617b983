<genotype version="1" fitness="161.7242619280688" generation="64" gait="sidewinding" sidewinding_index="0.9776">
  <horizontal>
    <sin>
      <sub>
        <mul>
          <time/>
          <add>
            <div>
              <const value="1.8224490251224794"/>
              <pi/>
            </div>
            <add>
              <pi/>
              <pi/>
            </add>
          </add>
        </mul>
        <segment/>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <div>
        <pi/>
        <div>
          <pi/>
          <div>
            <adf/>
            <const value="1.447206219665364"/>
          </div>
        </div>
      </div>
    </sin>
  </vertical>
</genotype>
