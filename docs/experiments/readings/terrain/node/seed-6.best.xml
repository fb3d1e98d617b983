<genotype version="1" fitness="168.68763395362035" generation="39" gait="sidewinding" sidewinding_index="0.9883">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <const value="1.3532737594188071"/>
          <segment/>
        </sub>
        <mul>
          <mul>
            <pi/>
            <time/>
          </mul>
          <mul>
            <const value="1.702773029196945"/>
            <const value="0.8806874296636782"/>
          </mul>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <add>
          <pi/>
          <const value="0.6308327458021319"/>
        </add>
        <adf/>
      </mul>
      <sin>
        <const value="0.25735067415072943"/>
      </sin>
    </sub>
  </vertical>
</genotype>
