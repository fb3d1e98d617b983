<genotype version="1" fitness="115.77906094118366" generation="4" gait="rolling" sidewinding_index="0.7791">
  <horizontal>
    <sin>
      <sub>
        <add>
          <time/>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
        <segment/>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <sub>
        <sin>
          <const value="0.9563747641520834"/>
        </sin>
        <div>
          <sub>
            <const value="0.4353190157565272"/>
            <pi/>
          </sub>
          <sin>
            <pi/>
          </sin>
        </div>
      </sub>
    </div>
  </vertical>
</genotype>
