<population size="6">
  <genotype version="1" fitness="69.27251109771278" gait="rolling">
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
          <adf/>
          <time/>
        </mul>
        <div>
          <cos>
            <time/>
          </cos>
          <add>
            <add>
              <mul>
                <time/>
                <adf/>
              </mul>
              <pi/>
            </add>
            <segment/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.3495635620873112" range="1.5274087811997363" threshold="0.23555071682158862"/>
  </genotype>
  <genotype version="1" fitness="66.48552181211956" gait="rolling">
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
          <const value="1.34281446988821"/>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.563784833417615" range="1.7948059895477988" threshold="0.23555071682158862"/>
  </genotype>
  <genotype version="1" fitness="66.28288150487742" gait="rolling">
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
          <adf/>
          <time/>
        </mul>
        <div>
          <lrf/>
          <cos>
            <lrf/>
          </cos>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.3495635620873112" range="1.057799939578532" threshold="0.23555071682158862"/>
  </genotype>
  <genotype version="1" fitness="66.28288150487742" gait="rolling">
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
          <cos>
            <lrf/>
          </cos>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.3495635620873112" range="1.057799939578532" threshold="0.23555071682158862"/>
  </genotype>
  <genotype version="1" fitness="66.13292782342896" gait="rolling">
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
          <adf/>
          <time/>
        </mul>
        <div>
          <lrf/>
          <const value="1.34281446988821"/>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.3495635620873112" range="1.057799939578532" threshold="0.23555071682158862"/>
  </genotype>
  <genotype version="1" fitness="66.13292782342896" gait="rolling">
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
          <const value="1.34281446988821"/>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.3495635620873112" range="1.057799939578532" threshold="0.23555071682158862"/>
  </genotype>
</population>
