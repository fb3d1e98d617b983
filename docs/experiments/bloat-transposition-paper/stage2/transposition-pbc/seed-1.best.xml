<genotype version="1" fitness="62.176015032437505" generation="47" gait="rolling" sidewinding_index="0.2673">
  <horizontal>
    <mul>
      <const value="0.8762428946401439"/>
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
  <sensor orientation="-0.28810500418953455" range="1.7568679592468595" threshold="0.14715857432107704"/>
</genotype>
