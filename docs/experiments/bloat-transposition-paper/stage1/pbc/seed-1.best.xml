<genotype version="1" fitness="150.417381703154" generation="46" gait="rolling" sidewinding_index="0.9997">
  <horizontal>
    <div>
      <sin>
        <mul>
          <time/>
          <time/>
        </mul>
      </sin>
      <add>
        <const value="1.8268377019937432"/>
        <mul>
          <const value="1.4598693506119607"/>
          <time/>
        </mul>
      </add>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <sub>
        <time/>
        <sub>
          <adf/>
          <adf/>
        </sub>
      </sub>
      <adf/>
    </mul>
  </vertical>
</genotype>
