<population size="6">
  <genotype version="1" fitness="76.2861481329092" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <const value="0.7217102438625871"/>
            </sub>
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
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <add>
              <pi/>
              <const value="0.5605525204621968"/>
            </add>
          </cos>
          <add>
            <pi/>
            <segment/>
          </add>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="76.2861481329092" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <const value="0.7217102438625871"/>
            </sub>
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
          </add>
          <add>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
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
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <add>
              <pi/>
              <const value="0.5605525204621968"/>
            </add>
          </cos>
          <add>
            <pi/>
            <segment/>
          </add>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="74.30089990339218" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <const value="0.7217102438625871"/>
            </sub>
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
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <const value="1.761945694312797"/>
          </cos>
          <pi/>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="72.63978581900479" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <const value="0.7217102438625871"/>
            </sub>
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
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <pi/>
          </cos>
          <add>
            <segment/>
            <const value="0.9674805512261768"/>
          </add>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="72.63978581900479" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <const value="0.7217102438625871"/>
            </sub>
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
      <sub>
        <mul>
          <adf/>
          <time/>
        </mul>
        <div>
          <cos>
            <pi/>
          </cos>
          <add>
            <segment/>
            <const value="0.9674805512261768"/>
          </add>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="61.38812951996477" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <const value="0.7217102438625871"/>
            </sub>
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
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <cos>
                <div>
                  <pi/>
                  <pi/>
                </div>
              </cos>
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
            <const value="1.761945694312797"/>
          </cos>
          <const value="1.309504997967448"/>
        </div>
      </sub>
    </vertical>
  </genotype>
</population>
