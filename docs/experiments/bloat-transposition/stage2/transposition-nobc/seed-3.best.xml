<genotype version="1" fitness="102.75179509957913" generation="52" gait="rolling" sidewinding_index="0.2271">
  <horizontal>
    <sin>
      <mul>
        <add>
          <add>
            <time/>
            <time/>
          </add>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <add>
              <mul>
                <time/>
                <mul>
                  <time/>
                  <const value="0.15724653974105962"/>
                </mul>
              </mul>
              <div>
                <add>
                  <sin>
                    <const value="1.588340011453199"/>
                  </sin>
                  <mul>
                    <lrf/>
                    <const value="1.1337031875765944"/>
                  </mul>
                </add>
                <const value="1.2349853181169226"/>
              </div>
            </add>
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
      <time/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="-1.213685144091103" range="1.358277642071165" threshold="0.306621949901802"/>
</genotype>
