<genotype version="1" fitness="120.0" generation="42" gait="rolling" sidewinding_index="0.2142">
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
                  <pi/>
                </mul>
                <div>
                  <pi/>
                  <const value="1.2349853181169226"/>
                </div>
              </add>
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
      <div>
        <const value="0.14444383295518692"/>
        <lrf/>
      </div>
      <div>
        <time/>
        <adf/>
      </div>
    </mul>
  </vertical>
  <sensor orientation="0.6701520911181302" range="0.9889186302818791" threshold="0.034796449710883116"/>
</genotype>
