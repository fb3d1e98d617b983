<population size="6">
  <genotype version="1" fitness="66.88454087409359" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.3627385520000592"/>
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
            <const value="0.6609747043955059"/>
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
            <time/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.5476547794178148" range="1.7856975696918502" threshold="0.036627385619736434"/>
  </genotype>
  <genotype version="1" fitness="66.88454087409359" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.3627385520000592"/>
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
            <const value="0.6609747043955059"/>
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
            <time/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.8951513235235241" range="1.7856975696918502" threshold="0.036627385619736434"/>
  </genotype>
  <genotype version="1" fitness="66.88454087409359" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.3627385520000592"/>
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
            <const value="0.6609747043955059"/>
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
            <time/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="1.4441176295404183" range="1.7856975696918502" threshold="0.036627385619736434"/>
  </genotype>
  <genotype version="1" fitness="66.88454087409359" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.3627385520000592"/>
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
            <const value="0.6609747043955059"/>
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
            <time/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.7122675517224971" range="0.29308505573270394" threshold="0.5717566508847349"/>
  </genotype>
  <genotype version="1" fitness="66.88454087409359" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.3627385520000592"/>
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
            <const value="0.6609747043955059"/>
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
            <time/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.7122675517224971" range="0.12405844851100528" threshold="0.41149108473461304"/>
  </genotype>
  <genotype version="1" fitness="66.88454087409359" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.3627385520000592"/>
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
            <const value="0.6609747043955059"/>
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
            <time/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.5476547794178148" range="1.566619618241786" threshold="0.7275592121873744"/>
  </genotype>
</population>
