<population size="6">
  <genotype version="1" fitness="69.43794709149975" gait="rolling">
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
  <genotype version="1" fitness="69.43794709149975" gait="rolling">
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
                <segment/>
                <segment/>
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
  <genotype version="1" fitness="67.42650124398844" gait="rolling">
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
    <sensor orientation="-0.19514985105217386" range="1.5421208174220877" threshold="0.7247734777840739"/>
  </genotype>
  <genotype version="1" fitness="67.42650124398844" gait="rolling">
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
                <segment/>
                <segment/>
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
    <sensor orientation="-0.19514985105217386" range="1.5421208174220877" threshold="0.7247734777840739"/>
  </genotype>
  <genotype version="1" fitness="67.42650124398844" gait="rolling">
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
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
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
    <sensor orientation="-0.19514985105217386" range="1.5421208174220877" threshold="0.7247734777840739"/>
  </genotype>
  <genotype version="1" fitness="61.141045953493" gait="rolling">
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
            <time/>
          </cos>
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
    <sensor orientation="-0.19514985105217386" range="1.5421208174220877" threshold="0.7247734777840739"/>
  </genotype>
</population>
