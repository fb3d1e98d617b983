<population size="6">
  <genotype version="1" fitness="77.03478079390065" gait="rolling">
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
            <cos>
              <const value="1.8197552222891589"/>
            </cos>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <lrf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.487119716728111" range="0.31838563792181274" threshold="0.1603552686562677"/>
  </genotype>
  <genotype version="1" fitness="77.03478079390065" gait="rolling">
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
            <cos>
              <const value="1.8197552222891589"/>
            </cos>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <lrf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.487119716728111" range="0.31838563792181274" threshold="0.2637962020224629"/>
  </genotype>
  <genotype version="1" fitness="75.70644429115183" gait="rolling">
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
            <cos>
              <const value="1.8197552222891589"/>
            </cos>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <sin>
              <pi/>
            </sin>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.487119716728111" range="0.31838563792181274" threshold="0.774515092386836"/>
  </genotype>
  <genotype version="1" fitness="75.70644429115183" gait="rolling">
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
            <cos>
              <const value="1.8197552222891589"/>
            </cos>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <sin>
              <pi/>
            </sin>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="1.0567452542830114" range="1.6701836448710408" threshold="0.649743376688942"/>
  </genotype>
  <genotype version="1" fitness="75.70644429115183" gait="rolling">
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
            <cos>
              <const value="1.8197552222891589"/>
            </cos>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <sin>
              <pi/>
            </sin>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="1.0567452542830114" range="1.838635398999965" threshold="0.649743376688942"/>
  </genotype>
  <genotype version="1" fitness="75.70644429115183" gait="rolling">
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
            <cos>
              <const value="1.8197552222891589"/>
            </cos>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <sin>
              <pi/>
            </sin>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.29848510503463466" range="1.7907141141360834" threshold="0.32720713708846516"/>
  </genotype>
</population>
