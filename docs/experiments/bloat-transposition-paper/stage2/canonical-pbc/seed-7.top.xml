<population size="6">
  <genotype version="1" fitness="70.32227763078723" gait="rolling">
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
                <lrf/>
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
            <const value="1.7306239085498125"/>
          </cos>
          <add>
            <add>
              <add>
                <const value="1.8197552222891589"/>
                <adf/>
              </add>
              <sin>
                <time/>
              </sin>
            </add>
            <sin>
              <time/>
            </sin>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.5542548846527742" range="0.8505365088922301" threshold="0.3901119853214157"/>
  </genotype>
  <genotype version="1" fitness="65.59692896769167" gait="rolling">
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
            <const value="1.7306239085498125"/>
          </cos>
          <add>
            <add>
              <const value="1.8197552222891589"/>
              <adf/>
            </add>
            <sin>
              <time/>
            </sin>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.2061079510079113" range="0.8505365088922301" threshold="0.7222491752213768"/>
  </genotype>
  <genotype version="1" fitness="65.59692896769167" gait="rolling">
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
            <const value="1.7306239085498125"/>
          </cos>
          <add>
            <add>
              <const value="1.8197552222891589"/>
              <adf/>
            </add>
            <sin>
              <time/>
            </sin>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.5542548846527742" range="0.7553271028216002" threshold="0.47814534718758767"/>
  </genotype>
  <genotype version="1" fitness="65.59692896769167" gait="rolling">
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
            <const value="1.7306239085498125"/>
          </cos>
          <add>
            <add>
              <const value="1.8197552222891589"/>
              <adf/>
            </add>
            <sin>
              <time/>
            </sin>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.7274147861511142" range="1.9923914361437616" threshold="0.3901119853214157"/>
  </genotype>
  <genotype version="1" fitness="65.59692896769167" gait="rolling">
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
            <const value="1.7306239085498125"/>
          </cos>
          <add>
            <add>
              <const value="1.8197552222891589"/>
              <adf/>
            </add>
            <sin>
              <time/>
            </sin>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.0450074180908033" range="1.9923914361437616" threshold="0.6260168654421103"/>
  </genotype>
  <genotype version="1" fitness="65.59692896769167" gait="rolling">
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
            <const value="1.7306239085498125"/>
          </cos>
          <add>
            <add>
              <const value="1.8197552222891589"/>
              <adf/>
            </add>
            <sin>
              <time/>
            </sin>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.8688016644776124" range="0.11964756955857567" threshold="0.6907318215012129"/>
  </genotype>
</population>
