<genotype version="1" fitness="266.1356838010254" generation="55" gait="rolling" sidewinding_index="0.9975">
  <horizontal>
    <sin>
      <sub>
        <div>
          <add>
            <time/>
            <segment/>
          </add>
          <cos>
            <const value="1.9093667484588364"/>
          </cos>
        </div>
        <time/>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <mul>
          <adf/>
          <const value="1.683035174910018"/>
        </mul>
        <const value="0.1977050479088267"/>
      </mul>
      <sub>
        <mul>
          <const value="0.9317341632669527"/>
          <sin>
            <adf/>
          </sin>
        </mul>
        <adf/>
      </sub>
    </sub>
  </vertical>
</genotype>
