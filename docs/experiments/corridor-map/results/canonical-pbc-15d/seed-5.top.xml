<population size="6">
  <genotype version="1" fitness="81.97443335732945" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.5627981658633658"/>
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
                <const value="0.6098456747951388"/>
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
            <lrf/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="1.002750077892245" range="1.7604554767583986" threshold="0.6535246693611095"/>
  </genotype>
  <genotype version="1" fitness="81.34700854419573" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.5627981658633658"/>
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
                <const value="0.6098456747951388"/>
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
            <lrf/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.2875399054591543" range="1.7604554767583986" threshold="0.324782237399781"/>
  </genotype>
  <genotype version="1" fitness="81.34700854419573" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.5627981658633658"/>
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
                <const value="0.6098456747951388"/>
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
          <cos>
            <lrf/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.2875399054591543" range="1.7604554767583986" threshold="0.324782237399781"/>
  </genotype>
  <genotype version="1" fitness="80.93331132431683" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.5627981658633658"/>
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
                <const value="0.6098456747951388"/>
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
            <lrf/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.8791190510505942" range="1.936074251103266" threshold="0.6690788976410674"/>
  </genotype>
  <genotype version="1" fitness="79.31152231954472" gait="rolling">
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
                <const value="0.6098456747951388"/>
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
            <lrf/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.2875399054591543" range="1.450494702490349" threshold="0.3468023806113925"/>
  </genotype>
  <genotype version="1" fitness="79.31152231954472" gait="rolling">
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
                <const value="0.6098456747951388"/>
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
            <lrf/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.2875399054591543" range="1.450494702490349" threshold="0.324782237399781"/>
  </genotype>
</population>
