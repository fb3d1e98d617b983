<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <const value="1.7030937867807154"/>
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
        <cos>
          <lrf/>
        </cos>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.4806671488548195" range="1.7304163148201812" threshold="0.36787740406302505"/>
  </genotype>
  <genotype version="1" fitness="119.03558031082179">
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
        <cos>
          <lrf/>
        </cos>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.4806671488548195" range="1.8682354810747144" threshold="0.4024241279670098"/>
  </genotype>
  <genotype version="1" fitness="115.8632452498708">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <const value="1.7030937867807154"/>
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
            <pi/>
            <const value="0.514688913576739"/>
          </sub>
          <sin>
            <div>
              <time/>
              <lrf/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.4806671488548195" range="1.979060089662758" threshold="0.7604193084932013"/>
  </genotype>
  <genotype version="1" fitness="113.90017546450011">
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
            <pi/>
            <const value="0.514688913576739"/>
          </sub>
          <sin>
            <div>
              <pi/>
              <const value="0.2036873663958194"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.4806671488548195" range="1.979060089662758" threshold="0.6684632955591406"/>
  </genotype>
  <genotype version="1" fitness="113.90017546450011">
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
            <pi/>
            <const value="0.514688913576739"/>
          </sub>
          <sin>
            <div>
              <pi/>
              <const value="0.2036873663958194"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.4806671488548195" range="1.979060089662758" threshold="0.4024241279670098"/>
  </genotype>
  <genotype version="1" fitness="113.90017546450011">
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
            <pi/>
            <const value="0.514688913576739"/>
          </sub>
          <sin>
            <div>
              <pi/>
              <const value="0.2036873663958194"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.4806671488548195" range="1.7976620253767375" threshold="0.36787740406302505"/>
  </genotype>
</population>
