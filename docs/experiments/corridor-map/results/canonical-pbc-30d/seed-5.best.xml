<genotype version="1" fitness="88.1949227905169" generation="79" gait="sidewinding" sidewinding_index="0.7641">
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
            <mul>
              <const value="1.1061965940414746"/>
              <const value="0.5412447650023362"/>
            </mul>
          </cos>
          <cos>
            <div>
              <lrf/>
              <mul>
                <add>
                  <const value="0.6745944203686098"/>
                  <sub>
                    <segment/>
                    <time/>
                  </sub>
                </add>
                <lrf/>
              </mul>
            </div>
          </cos>
        </add>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
  <sensor orientation="-0.03869589665840789" range="0.3140125407344525" threshold="0.5575736176875791"/>
</genotype>
