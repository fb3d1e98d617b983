<genotype version="1" fitness="120.0" generation="50" gait="rolling" sidewinding_index="0.1908">
  <horizontal>
    <sin>
      <sin>
        <mul>
          <add>
            <add>
              <add>
                <time/>
                <segment/>
              </add>
              <add>
                <mul>
                  <time/>
                  <pi/>
                </mul>
                <div>
                  <pi/>
                  <time/>
                </div>
              </add>
            </add>
            <add>
              <add>
                <time/>
                <time/>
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
          </add>
          <cos>
            <div>
              <pi/>
              <const value="1.2349853181169226"/>
            </div>
          </cos>
        </mul>
      </sin>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <mul>
          <mul>
            <mul>
              <time/>
              <adf/>
            </mul>
            <const value="1.072187014493951"/>
          </mul>
          <const value="1.072187014493951"/>
        </mul>
        <const value="1.072187014493951"/>
      </mul>
      <const value="1.072187014493951"/>
    </mul>
  </vertical>
  <sensor orientation="-1.5154887288548566" range="0.8618252401098763" threshold="0.6279022464685455"/>
</genotype>
