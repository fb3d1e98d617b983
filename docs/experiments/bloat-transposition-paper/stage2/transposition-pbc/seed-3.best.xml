<genotype version="1" fitness="61.22578845342299" generation="11" gait="rolling" sidewinding_index="0.2125">
  <horizontal>
    <mul>
      <cos>
        <mul>
          <const value="1.1061965940414746"/>
          <const value="0.5412447650023362"/>
        </mul>
      </cos>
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
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <time/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="0.7634692728682535" range="1.9510148392344238" threshold="0.6414776908095794"/>
</genotype>
