<population size="6">
  <genotype version="1" fitness="76.19389900809664" gait="rolling">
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
              <segment/>
              <time/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="0.6098456747951388"/>
                <const value="0.733980586601316"/>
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
            <adf/>
          </cos>
          <add>
            <const value="1.5421650349197031"/>
            <lrf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.783319027241863" range="1.9092406830035737" threshold="0.2423453619013422"/>
  </genotype>
  <genotype version="1" fitness="76.02416309636412" gait="rolling">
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
              <segment/>
              <time/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="0.6098456747951388"/>
                <const value="0.733980586601316"/>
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
            <adf/>
          </cos>
          <add>
            <const value="1.5421650349197031"/>
            <lrf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.0652745441486688" range="1.7603504975383768" threshold="0.1426100301826661"/>
  </genotype>
  <genotype version="1" fitness="75.18373569354628" gait="rolling">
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
              <segment/>
              <time/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="0.6098456747951388"/>
                <const value="0.733980586601316"/>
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
            <adf/>
          </cos>
          <add>
            <const value="1.5421650349197031"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.1359716166964171" range="0.34665870868569226" threshold="0.32865061776152305"/>
  </genotype>
  <genotype version="1" fitness="75.01274377308444" gait="rolling">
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
              <segment/>
              <time/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="0.6098456747951388"/>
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
            <adf/>
          </cos>
          <add>
            <const value="1.5421650349197031"/>
            <lrf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.5542548846527742" range="1.9092406830035737" threshold="0.4005168392620945"/>
  </genotype>
  <genotype version="1" fitness="73.28984005295203" gait="rolling">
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
              <segment/>
              <time/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="0.6098456747951388"/>
                <const value="0.733980586601316"/>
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
            <adf/>
          </cos>
          <add>
            <const value="1.5421650349197031"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.8199975412084161" range="1.772289067296522" threshold="0.38490695132891956"/>
  </genotype>
  <genotype version="1" fitness="73.28984005295203" gait="rolling">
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
              <segment/>
              <time/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="0.6098456747951388"/>
                <const value="0.733980586601316"/>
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
            <adf/>
          </cos>
          <add>
            <const value="1.5421650349197031"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.7226428704768759" range="1.7773346056610895" threshold="0.32865061776152305"/>
  </genotype>
</population>
