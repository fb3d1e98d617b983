<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <sub>
          <time/>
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
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <time/>
          <const value="0.6594902165699492"/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="0.30950697081218204" range="0.37972458168249756" threshold="0.20493375118425708"/>
  </genotype>
  <genotype version="1" fitness="118.95640692802604">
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
          <time/>
          <sin>
            <const value="0.8795205708502007"/>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.4299330434455084" range="0.37972458168249756" threshold="0.19802888486900413"/>
  </genotype>
  <genotype version="1" fitness="118.95640692802604">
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
          <time/>
          <sin>
            <const value="0.8795205708502007"/>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.5328055682132171" range="0.9942491818662881" threshold="0.4183390241304723"/>
  </genotype>
  <genotype version="1" fitness="118.95640692802604">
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
          <time/>
          <sin>
            <const value="0.8795205708502007"/>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.5328055682132171" range="0.9942491818662881" threshold="0.605798785945607"/>
  </genotype>
  <genotype version="1" fitness="118.95640692802604">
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
          <time/>
          <sin>
            <const value="0.8795205708502007"/>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.5328055682132171" range="0.9942491818662881" threshold="0.7244191506399136"/>
  </genotype>
  <genotype version="1" fitness="118.95640692802604">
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
          <time/>
          <sin>
            <const value="0.8795205708502007"/>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="0.762782626289936" range="1.186034788364089" threshold="0.7481932109663496"/>
  </genotype>
</population>
