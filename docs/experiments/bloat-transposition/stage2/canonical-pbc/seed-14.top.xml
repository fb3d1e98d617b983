<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="1.0673511724334757"/>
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
        <const value="1.6034218508221405"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.8240819211619921" range="1.8434288770690372" threshold="0.5877961102254963"/>
  </genotype>
  <genotype version="1" fitness="117.76784268060764">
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
                <const value="0.9923892460011279"/>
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
              <lrf/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.1313465345674607" range="0.3649953773893402" threshold="0.49353099668408795"/>
  </genotype>
  <genotype version="1" fitness="114.21417216404343">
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
                <const value="0.9923892460011279"/>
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
              <lrf/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.1313465345674607" range="0.3649953773893402" threshold="0.7249568364470258"/>
  </genotype>
  <genotype version="1" fitness="107.80422953536221">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="1.0673511724334757"/>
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
        <const value="1.6034218508221405"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.8240819211619921" range="1.4609973270160768" threshold="0.36691348131825763"/>
  </genotype>
  <genotype version="1" fitness="105.9778601758509">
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
                <const value="0.9923892460011279"/>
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
            <const value="0.23729818566431793"/>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.1313465345674607" range="0.3649953773893402" threshold="0.5788140106129379"/>
  </genotype>
  <genotype version="1" fitness="105.9778601758509">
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
                <const value="0.9923892460011279"/>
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
            <const value="0.23729818566431793"/>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.2564813780068147" range="0.3649953773893402" threshold="0.5788140106129379"/>
  </genotype>
</population>
