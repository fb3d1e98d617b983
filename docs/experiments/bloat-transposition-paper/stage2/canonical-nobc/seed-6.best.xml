<genotype version="1" fitness="69.68288498477543" generation="30" gait="rolling" sidewinding_index="0.3153">
  <horizontal>
    <div>
      <sin>
        <add>
          <add>
            <time/>
            <segment/>
          </add>
          <mul>
            <time/>
            <pi/>
          </mul>
        </add>
      </sin>
      <cos>
        <lrf/>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <time/>
    </mul>
  </vertical>
  <sensor orientation="-1.5428493294770116" range="1.9596583681520638" threshold="0.0204361269525541"/>
</genotype>
