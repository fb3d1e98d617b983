<population size="6">
  <genotype version="1" fitness="75.28760479041243" gait="rolling">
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
              <sin>
                <cos>
                  <div>
                    <const value="1.7428596951376485"/>
                    <const value="1.7046981801942986"/>
                  </div>
                </cos>
              </sin>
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
      <add>
        <lrf/>
        <adf/>
      </add>
    </vertical>
    <sensor orientation="-1.03351978959937" range="0.4230675503432054" threshold="0.2745289667708602"/>
  </genotype>
  <genotype version="1" fitness="72.13504984601151" gait="rolling">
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
              <sin>
                <cos>
                  <div>
                    <const value="1.7428596951376485"/>
                    <const value="1.7046981801942986"/>
                  </div>
                </cos>
              </sin>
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
      <add>
        <lrf/>
        <adf/>
      </add>
    </vertical>
    <sensor orientation="-1.03351978959937" range="0.4230675503432054" threshold="0.2612639407173565"/>
  </genotype>
  <genotype version="1" fitness="71.67570833206834" gait="rolling">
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
              <sin>
                <cos>
                  <div>
                    <const value="1.7428596951376485"/>
                    <const value="1.7046981801942986"/>
                  </div>
                </cos>
              </sin>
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
      <add>
        <lrf/>
        <adf/>
      </add>
    </vertical>
    <sensor orientation="-1.03351978959937" range="1.3939732490285288" threshold="0.5531505276253563"/>
  </genotype>
  <genotype version="1" fitness="71.3002844071007" gait="rolling">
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
              <sin>
                <cos>
                  <div>
                    <const value="1.7428596951376485"/>
                    <const value="1.7046981801942986"/>
                  </div>
                </cos>
              </sin>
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
      <add>
        <lrf/>
        <adf/>
      </add>
    </vertical>
    <sensor orientation="1.3583773117865396" range="0.4230675503432054" threshold="0.2612639407173565"/>
  </genotype>
  <genotype version="1" fitness="63.31567982694631" gait="rolling">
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
              <sin>
                <cos>
                  <div>
                    <const value="1.7428596951376485"/>
                    <const value="1.7046981801942986"/>
                  </div>
                </cos>
              </sin>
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
      <adf/>
    </vertical>
    <sensor orientation="0.8632915335908597" range="1.195525368778677" threshold="0.051635103951509304"/>
  </genotype>
  <genotype version="1" fitness="63.31567982694631" gait="rolling">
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
              <sin>
                <cos>
                  <div>
                    <const value="1.7428596951376485"/>
                    <const value="1.7046981801942986"/>
                  </div>
                </cos>
              </sin>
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
      <adf/>
    </vertical>
    <sensor orientation="-1.2601464506365043" range="1.3939732490285288" threshold="0.4989025408434297"/>
  </genotype>
</population>
