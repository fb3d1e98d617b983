<genotype version="1" fitness="72.12214127655297" generation="53" gait="rolling" sidewinding_index="0.3947">
  <horizontal>
    <sin>
      <mul>
        <add>
          <sub>
            <div>
              <time/>
              <const value="0.6659084472834105"/>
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
              <pi/>
            </div>
          </cos>
        </add>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <const value="1.7089031265517112"/>
        <adf/>
      </mul>
      <div>
        <adf/>
        <add>
          <pi/>
          <add>
            <lrf/>
            <add>
              <mul>
                <segment/>
                <const value="1.771370785627964"/>
              </mul>
              <pi/>
            </add>
          </add>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="-0.06834536969531158" range="1.5185318041939424" threshold="0.2683953090717137"/>
</genotype>
