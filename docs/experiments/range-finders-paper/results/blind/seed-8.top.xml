<population size="6">
  <genotype version="1" fitness="78.2411947265182" gait="rolling">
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
                <const value="1.8067916485164015"/>
              </div>
            </sub>
            <add>
              <segment/>
              <mul>
                <pi/>
                <time/>
              </mul>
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
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <pi/>
          <adf/>
        </mul>
        <div>
          <cos>
            <time/>
          </cos>
          <add>
            <adf/>
            <pi/>
          </add>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="75.13035688366487" gait="rolling">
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
                <const value="1.8067916485164015"/>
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
                          <const value="0.5412447650023362"/>
                          <const value="1.1061965940414746"/>
                        </mul>
                      </cos>
                      <cos>
                        <mul>
                          <const value="1.1061965940414746"/>
                          <const value="0.5412447650023362"/>
                        </mul>
                      </cos>
                    </add>
                  </mul>
                </sin>
                <time/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <pi/>
          <adf/>
        </mul>
        <div>
          <cos>
            <segment/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <segment/>
          </add>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="73.8721941770455" gait="rolling">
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
                <const value="1.8067916485164015"/>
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
                <sin>
                  <mul>
                    <pi/>
                    <sin>
                      <add>
                        <segment/>
                        <time/>
                      </add>
                    </sin>
                  </mul>
                </sin>
                <add>
                  <segment/>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                </add>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <pi/>
          <adf/>
        </mul>
        <div>
          <cos>
            <segment/>
          </cos>
          <pi/>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="72.74113433150956" gait="rolling">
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
                <const value="1.8067916485164015"/>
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
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <pi/>
          <adf/>
        </mul>
        <div>
          <cos>
            <div>
              <cos>
                <div>
                  <cos>
                    <segment/>
                  </cos>
                  <pi/>
                </div>
              </cos>
              <add>
                <const value="1.8197552222891589"/>
                <segment/>
              </add>
            </div>
          </cos>
          <add>
            <pi/>
            <add>
              <pi/>
              <const value="0.7959568894264484"/>
            </add>
          </add>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="72.72929189199809" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.5412447650023362"/>
              </div>
              <div>
                <segment/>
                <const value="1.8067916485164015"/>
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
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <pi/>
          <adf/>
        </mul>
        <div>
          <cos>
            <sin>
              <time/>
            </sin>
          </cos>
          <add>
            <adf/>
            <pi/>
          </add>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="68.84922699527449" gait="rolling">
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
                <const value="1.8067916485164015"/>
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
                <const value="0.5412447650023362"/>
                <const value="1.1061965940414746"/>
              </mul>
            </cos>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <pi/>
          <adf/>
        </mul>
        <div>
          <sin>
            <pi/>
          </sin>
          <adf/>
        </div>
      </sub>
    </vertical>
  </genotype>
</population>
