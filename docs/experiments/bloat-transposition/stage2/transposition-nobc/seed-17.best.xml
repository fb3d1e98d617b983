<genotype version="1" fitness="120.0" generation="7" gait="rolling" sidewinding_index="0.0975">
  <horizontal>
    <div>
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
                <time/>
                <segment/>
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
      <const value="0.8815743098489075"/>
    </div>
  </horizontal>
  <vertical>
    <sin>
      <cos>
        <sub>
          <sub>
            <adf/>
            <adf/>
          </sub>
          <mul>
            <const value="1.8585427298217059"/>
            <adf/>
          </mul>
        </sub>
      </cos>
    </sin>
  </vertical>
  <sensor orientation="-1.3077297419298761" range="0.6914951328343504" threshold="0.47449504459869263"/>
</genotype>
