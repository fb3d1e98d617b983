<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
                <sub>
                  <segment/>
                  <mul>
                    <sub>
                      <segment/>
                      <time/>
                    </sub>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                  </mul>
                </sub>
                <segment/>
              </sub>
            </sub>
            <cos>
              <add>
                <lrf/>
                <lrf/>
              </add>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <time/>
          <pi/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="0.871899036022814" range="1.460541796246774" threshold="0.7189378654437796"/>
  </genotype>
  <genotype version="1" fitness="103.22581796355327">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <lrf/>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="1.1322100406733675" range="1.868438292679022" threshold="0.6920294989898574"/>
  </genotype>
  <genotype version="1" fitness="97.58780841370115">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
                <sub>
                  <segment/>
                  <mul>
                    <sub>
                      <segment/>
                      <time/>
                    </sub>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                  </mul>
                </sub>
                <segment/>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="0.741435601076345"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <sub>
            <pi/>
            <const value="0.514688913576739"/>
          </sub>
          <sin>
            <div>
              <pi/>
              <const value="0.5194619713090063"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="0.871899036022814" range="1.966888806804759" threshold="0.36246744525041125"/>
  </genotype>
  <genotype version="1" fitness="96.72958317018008">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
                <sub>
                  <segment/>
                  <mul>
                    <sub>
                      <segment/>
                      <time/>
                    </sub>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                  </mul>
                </sub>
                <segment/>
              </sub>
            </sub>
            <cos>
              <add>
                <lrf/>
                <lrf/>
              </add>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <sub>
            <pi/>
            <const value="0.514688913576739"/>
          </sub>
          <sin>
            <div>
              <pi/>
              <const value="0.5194619713090063"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="0.871899036022814" range="1.460541796246774" threshold="0.7189378654437796"/>
  </genotype>
  <genotype version="1" fitness="93.59822138741512">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <lrf/>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="1.069059797027243"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="1.1322100406733675" range="1.0602385951778186" threshold="0.7722837767269513"/>
  </genotype>
  <genotype version="1" fitness="91.49231036835343">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
                <sub>
                  <segment/>
                  <mul>
                    <sub>
                      <segment/>
                      <time/>
                    </sub>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                  </mul>
                </sub>
                <segment/>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <sub>
            <segment/>
            <lrf/>
          </sub>
          <sin>
            <div>
              <pi/>
              <const value="0.5194619713090063"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="0.871899036022814" range="1.868438292679022" threshold="0.6920294989898574"/>
  </genotype>
</population>
