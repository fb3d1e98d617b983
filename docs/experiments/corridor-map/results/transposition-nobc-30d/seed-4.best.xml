<genotype version="1" fitness="87.26484838539464" generation="70" gait="sidewinding" sidewinding_index="0.8233">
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
        <add>
          <sin>
            <time/>
          </sin>
          <div>
            <lrf/>
            <segment/>
          </div>
        </add>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <cos>
        <const value="0.43855032447727393"/>
      </cos>
      <sub>
        <mul>
          <cos>
            <const value="0.43855032447727393"/>
          </cos>
          <sub>
            <mul>
              <time/>
              <adf/>
            </mul>
            <sin>
              <const value="0.13014351346980702"/>
            </sin>
          </sub>
        </mul>
        <sin>
          <const value="0.43855032447727393"/>
        </sin>
      </sub>
    </mul>
  </vertical>
  <sensor orientation="0.9044292761890067" range="0.8271641928130521" threshold="0.25478421764161274"/>
</genotype>
