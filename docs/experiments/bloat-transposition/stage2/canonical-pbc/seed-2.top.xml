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
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.4996938619265334"/>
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
            <lrf/>
          </sub>
          <sin>
            <div>
              <time/>
              <const value="1.6034218508221405"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.2820338782354916" range="0.5199462325874528" threshold="0.1686686807587972"/>
  </genotype>
  <genotype version="1" fitness="117.44302264597546">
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
                      <div>
                        <const value="0.33083096191088246"/>
                        <const value="0.5016283854145918"/>
                      </div>
                      <add>
                        <segment/>
                        <time/>
                      </add>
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
              <const value="1.6034218508221405"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.408413257461959" range="1.918680868167689" threshold="0.1329982647228795"/>
  </genotype>
  <genotype version="1" fitness="117.44302264597546">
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
                      <div>
                        <const value="0.33083096191088246"/>
                        <const value="0.5016283854145918"/>
                      </div>
                      <add>
                        <segment/>
                        <time/>
                      </add>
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
              <const value="1.6034218508221405"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.408413257461959" range="1.2401909993347426" threshold="0.5061797891627599"/>
  </genotype>
  <genotype version="1" fitness="117.44302264597546">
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
                      <div>
                        <const value="0.33083096191088246"/>
                        <const value="0.5016283854145918"/>
                      </div>
                      <add>
                        <segment/>
                        <time/>
                      </add>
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
              <const value="1.6034218508221405"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.408413257461959" range="1.1214341249306667" threshold="0.1329982647228795"/>
  </genotype>
  <genotype version="1" fitness="117.44302264597546">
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
                      <div>
                        <const value="0.33083096191088246"/>
                        <const value="0.5016283854145918"/>
                      </div>
                      <add>
                        <segment/>
                        <time/>
                      </add>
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
              <const value="1.6034218508221405"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.408413257461959" range="1.4985334446571434" threshold="0.1329982647228795"/>
  </genotype>
  <genotype version="1" fitness="117.44302264597546">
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
                      <div>
                        <const value="0.33083096191088246"/>
                        <const value="0.5016283854145918"/>
                      </div>
                      <add>
                        <segment/>
                        <time/>
                      </add>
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
              <const value="1.6034218508221405"/>
            </div>
          </sin>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.408413257461959" range="1.918680868167689" threshold="0.01098852221978677"/>
  </genotype>
</population>
