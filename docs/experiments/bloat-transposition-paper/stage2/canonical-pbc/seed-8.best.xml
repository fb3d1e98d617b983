<genotype version="1" fitness="69.43794709149975" generation="65" gait="rolling" sidewinding_index="0.358">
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
        <lrf/>
        <add>
          <const value="1.8197552222891589"/>
          <add>
            <const value="0.7634171838323631"/>
            <adf/>
          </add>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="-0.19514985105217386" range="1.3534059036530357" threshold="0.4303497335666283"/>
</genotype>
