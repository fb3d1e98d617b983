<genotype version="1" fitness="120.0" generation="21" gait="rolling" sidewinding_index="0.2076">
  <horizontal>
    <cos>
      <add>
        <add>
          <sub>
            <sub>
              <segment/>
              <add>
                <segment/>
                <const value="0.015322881378919684"/>
              </add>
            </sub>
            <sub>
              <mul>
                <lrf/>
                <lrf/>
              </mul>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
          </sub>
          <sin>
            <const value="1.4880510388193862"/>
          </sin>
        </add>
        <div>
          <mul>
            <time/>
            <const value="0.7196207205037877"/>
          </mul>
          <mul>
            <const value="0.741435601076345"/>
            <const value="0.15634177638391544"/>
          </mul>
        </div>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <time/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="0.617353924079505" range="0.24413020906677532" threshold="0.5658927976468561"/>
</genotype>
