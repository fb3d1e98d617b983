<population size="6">
  <genotype version="1" fitness="120.17211211806841">
    <horizontal>
      <div>
        <mul>
          <const value="0.8598180000100022"/>
          <time/>
        </mul>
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
                  <const value="1.418303920603997"/>
                </div>
              </sub>
              <add>
                <sin>
                  <sub>
                    <time/>
                    <pi/>
                  </sub>
                </sin>
                <sin>
                  <const value="0.008282806419498856"/>
                </sin>
              </add>
            </add>
            <add>
              <cos>
                <div>
                  <pi/>
                  <pi/>
                </div>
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
      </div>
    </horizontal>
    <vertical>
      <add>
        <adf/>
        <adf/>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="92.60322380445757">
    <horizontal>
      <div>
        <time/>
        <add>
          <const value="0.8440234157967268"/>
          <cos>
            <add>
              <sub>
                <div>
                  <time/>
                  <const value="0.6098456747951388"/>
                </div>
                <div>
                  <segment/>
                  <const value="1.418303920603997"/>
                </div>
              </sub>
              <add>
                <sin>
                  <pi/>
                </sin>
                <sin>
                  <const value="0.008282806419498856"/>
                </sin>
              </add>
            </add>
          </cos>
        </add>
      </div>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="92.22743511118694">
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
                <const value="1.418303920603997"/>
              </div>
            </sub>
            <add>
              <sin>
                <const value="1.146416923275669"/>
              </sin>
              <sin>
                <const value="0.008282806419498856"/>
              </sin>
            </add>
          </add>
          <add>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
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
      <sin>
        <sin>
          <add>
            <adf/>
            <adf/>
          </add>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="91.59526321862158">
    <horizontal>
      <sin>
        <sub>
          <div>
            <time/>
            <const value="0.6098456747951388"/>
          </div>
          <div>
            <segment/>
            <const value="1.418303920603997"/>
          </div>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="90.62627872650289">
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
                <const value="1.418303920603997"/>
              </div>
            </sub>
            <add>
              <sin>
                <pi/>
              </sin>
              <sin>
                <sub>
                  <time/>
                  <pi/>
                </sub>
              </sin>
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
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="89.76449323924692">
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
                <const value="1.418303920603997"/>
              </div>
            </sub>
            <add>
              <sin>
                <pi/>
              </sin>
              <sin>
                <time/>
              </sin>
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
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
</population>
