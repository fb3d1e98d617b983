<genotype version="1" fitness="78.87906287448723" generation="67" gait="rolling" sidewinding_index="0.757">
  <horizontal>
    <sin>
      <mul>
        <add>
          <sub>
            <div>
              <time/>
              <const value="0.6098456747951388"/>
            </div>
            <div>
              <segment/>
              <pi/>
            </div>
          </sub>
          <add>
            <time/>
            <segment/>
          </add>
        </add>
        <add>
          <cos>
            <mul>
              <const value="1.1061965940414746"/>
              <const value="0.5412447650023362"/>
            </mul>
          </cos>
          <cos>
            <div>
              <pi/>
              <mul>
                <lrf/>
                <time/>
              </mul>
            </div>
          </cos>
        </add>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <adf/>
        <time/>
      </mul>
      <div>
        <cos>
          <mul>
            <time/>
            <adf/>
          </mul>
        </cos>
        <add>
          <const value="1.8197552222891589"/>
          <adf/>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="-0.24289942247554963" range="1.8016762367722534" threshold="0.7834613754082773"/>
</genotype>
