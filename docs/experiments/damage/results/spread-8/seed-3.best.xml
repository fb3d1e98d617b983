<genotype version="1" fitness="106.91017345538086" generation="9" gait="rolling" sidewinding_index="0.9912">
  <horizontal>
    <cos>
      <mul>
        <time/>
        <add>
          <pi/>
          <pi/>
        </add>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <sub>
        <add>
          <adf/>
          <const value="1.8344153160008327"/>
        </add>
        <div>
          <adf/>
          <const value="1.2845179982833694"/>
        </div>
      </sub>
    </mul>
  </vertical>
</genotype>
