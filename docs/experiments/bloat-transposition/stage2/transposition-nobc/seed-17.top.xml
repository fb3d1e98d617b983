<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <div>
        <sin>
          <mul>
            <add>
              <add>
                <time/>
                <time/>
              </add>
              <add>
                <add>
                  <time/>
                  <time/>
                </add>
                <add>
                  <time/>
                  <segment/>
                </add>
              </add>
            </add>
            <cos>
              <div>
                <pi/>
                <const value="1.2349853181169226"/>
              </div>
            </cos>
          </mul>
        </sin>
        <const value="0.8815743098489075"/>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <sub>
            <sub>
              <adf/>
              <adf/>
            </sub>
            <mul>
              <const value="1.8585427298217059"/>
              <adf/>
            </mul>
          </sub>
        </cos>
      </sin>
    </vertical>
    <sensor orientation="-1.3077297419298761" range="0.6914951328343504" threshold="0.47449504459869263"/>
  </genotype>
  <genotype version="1" fitness="85.70667255255717">
    <horizontal>
      <mul>
        <pi/>
        <mul>
          <sub>
            <segment/>
            <cos>
              <sin>
                <div>
                  <sub>
                    <time/>
                    <segment/>
                  </sub>
                  <sub>
                    <mul>
                      <const value="0.46248507781222115"/>
                      <lrf/>
                    </mul>
                    <add>
                      <add>
                        <mul>
                          <time/>
                          <pi/>
                        </mul>
                        <div>
                          <pi/>
                          <time/>
                        </div>
                      </add>
                      <add>
                        <time/>
                        <segment/>
                      </add>
                    </add>
                  </sub>
                </div>
              </sin>
            </cos>
          </sub>
          <sin>
            <add>
              <add>
                <time/>
                <segment/>
              </add>
              <add>
                <mul>
                  <time/>
                  <pi/>
                </mul>
                <div>
                  <pi/>
                  <pi/>
                </div>
              </add>
            </add>
          </sin>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <pi/>
          <div>
            <time/>
            <adf/>
          </div>
        </mul>
        <const value="0.5217943930588083"/>
      </mul>
    </vertical>
    <sensor orientation="-1.4552568501287846" range="1.1783256449820447" threshold="0.47449504459869263"/>
  </genotype>
  <genotype version="1" fitness="85.18688464858559">
    <horizontal>
      <div>
        <sin>
          <mul>
            <add>
              <add>
                <time/>
                <time/>
              </add>
              <add>
                <time/>
                <segment/>
              </add>
            </add>
            <cos>
              <div>
                <pi/>
                <const value="1.2349853181169226"/>
              </div>
            </cos>
          </mul>
        </sin>
        <const value="0.8815743098489075"/>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <sub>
            <sub>
              <adf/>
              <adf/>
            </sub>
            <mul>
              <const value="1.8585427298217059"/>
              <adf/>
            </mul>
          </sub>
        </cos>
      </sin>
    </vertical>
    <sensor orientation="-1.3077297419298761" range="1.9957509937536553" threshold="0.6537231174938367"/>
  </genotype>
  <genotype version="1" fitness="85.18688464858559">
    <horizontal>
      <div>
        <sin>
          <mul>
            <add>
              <add>
                <time/>
                <time/>
              </add>
              <add>
                <time/>
                <segment/>
              </add>
            </add>
            <cos>
              <div>
                <pi/>
                <const value="1.2349853181169226"/>
              </div>
            </cos>
          </mul>
        </sin>
        <const value="0.8815743098489075"/>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <sub>
            <sub>
              <adf/>
              <adf/>
            </sub>
            <mul>
              <const value="1.8585427298217059"/>
              <adf/>
            </mul>
          </sub>
        </cos>
      </sin>
    </vertical>
    <sensor orientation="-1.3077297419298761" range="1.1783256449820447" threshold="0.47449504459869263"/>
  </genotype>
  <genotype version="1" fitness="85.18688464858559">
    <horizontal>
      <div>
        <sin>
          <mul>
            <add>
              <add>
                <time/>
                <time/>
              </add>
              <add>
                <time/>
                <segment/>
              </add>
            </add>
            <cos>
              <div>
                <pi/>
                <const value="1.2349853181169226"/>
              </div>
            </cos>
          </mul>
        </sin>
        <const value="0.8815743098489075"/>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <sub>
            <sub>
              <adf/>
              <adf/>
            </sub>
            <mul>
              <const value="1.8585427298217059"/>
              <adf/>
            </mul>
          </sub>
        </cos>
      </sin>
    </vertical>
    <sensor orientation="-1.3077297419298761" range="1.9957509937536553" threshold="0.17488006992861765"/>
  </genotype>
  <genotype version="1" fitness="85.18688464858559">
    <horizontal>
      <div>
        <sin>
          <mul>
            <add>
              <add>
                <time/>
                <time/>
              </add>
              <add>
                <time/>
                <segment/>
              </add>
            </add>
            <cos>
              <div>
                <pi/>
                <const value="1.2349853181169226"/>
              </div>
            </cos>
          </mul>
        </sin>
        <const value="0.8815743098489075"/>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <sub>
            <sub>
              <adf/>
              <adf/>
            </sub>
            <mul>
              <const value="1.8585427298217059"/>
              <adf/>
            </mul>
          </sub>
        </cos>
      </sin>
    </vertical>
    <sensor orientation="-1.3077297419298761" range="0.6914951328343504" threshold="0.47449504459869263"/>
  </genotype>
</population>
