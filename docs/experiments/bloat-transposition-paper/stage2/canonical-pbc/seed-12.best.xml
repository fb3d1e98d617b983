<genotype version="1" fitness="59.96630783014017" generation="23" gait="rolling" sidewinding_index="0.2567">
  <horizontal>
    <cos>
      <add>
        <div>
          <segment/>
          <const value="1.8067916485164015"/>
        </div>
        <mul>
          <pi/>
          <time/>
        </mul>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <sub>
        <lrf/>
        <adf/>
      </sub>
      <sub>
        <lrf/>
        <const value="0.02699261720140589"/>
      </sub>
    </div>
  </vertical>
  <sensor orientation="-0.426907529802812" range="1.5161085558658771" threshold="0.6136846886617311"/>
</genotype>
