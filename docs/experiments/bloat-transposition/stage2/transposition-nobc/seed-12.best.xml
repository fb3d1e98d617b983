<genotype version="1" fitness="105.27246704086141" generation="15" gait="rolling" sidewinding_index="0.1852">
  <horizontal>
    <mul>
      <mul>
        <const value="0.2890033372958074"/>
        <pi/>
      </mul>
      <sin>
        <add>
          <add>
            <add>
              <time/>
              <time/>
            </add>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <div>
              <pi/>
              <const value="1.2349853181169226"/>
            </div>
          </add>
        </add>
      </sin>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <pi/>
      <div>
        <time/>
        <adf/>
      </div>
    </mul>
  </vertical>
  <sensor orientation="-0.14571925083075077" range="0.3186508260345502" threshold="0.7039597359435732"/>
</genotype>
