<genotype version="1" fitness="120.0" generation="27" gait="rolling" sidewinding_index="0.2276">
  <horizontal>
    <sin>
      <mul>
        <add>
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
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <div>
              <sin>
                <pi/>
              </sin>
              <const value="1.2349853181169226"/>
            </div>
          </add>
        </add>
        <cos>
          <div>
            <pi/>
            <const value="1.2349853181169226"/>
          </div>
        </cos>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <pi/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="0.49459040296565426" range="1.9381283097379856" threshold="0.054330661768489205"/>
</genotype>
