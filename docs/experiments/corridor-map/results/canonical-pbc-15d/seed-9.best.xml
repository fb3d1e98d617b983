<genotype version="1" fitness="80.68901483249437" generation="55" gait="rolling" sidewinding_index="0.7345">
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
        <time/>
        <adf/>
      </mul>
      <div>
        <cos>
          <const value="0.26983460324945097"/>
        </cos>
        <add>
          <const value="1.8197552222891589"/>
          <mul>
            <mul>
              <cos>
                <time/>
              </cos>
              <lrf/>
            </mul>
            <pi/>
          </mul>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="-1.3603333773867399" range="1.0588731769868793" threshold="0.2508230579424681"/>
</genotype>
