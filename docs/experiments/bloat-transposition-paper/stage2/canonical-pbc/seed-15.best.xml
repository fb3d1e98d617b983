<genotype version="1" fitness="75.28760479041243" generation="78" gait="rolling" sidewinding_index="0.3796">
  <horizontal>
    <sin>
      <mul>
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
        <add>
          <cos>
            <sin>
              <cos>
                <div>
                  <const value="1.7428596951376485"/>
                  <const value="1.7046981801942986"/>
                </div>
              </cos>
            </sin>
          </cos>
          <cos>
            <div>
              <pi/>
              <pi/>
            </div>
          </cos>
        </add>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <add>
      <lrf/>
      <adf/>
    </add>
  </vertical>
  <sensor orientation="-1.03351978959937" range="0.4230675503432054" threshold="0.2745289667708602"/>
</genotype>
