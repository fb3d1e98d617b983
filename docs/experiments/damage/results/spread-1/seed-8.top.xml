<population size="6">
  <genotype version="1" fitness="286.67420098246083">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <sub>
                  <const value="0.8570282926191242"/>
                  <const value="1.2907598328481473"/>
                </sub>
                <mul>
                  <const value="0.8822433806337524"/>
                  <segment/>
                </mul>
              </add>
              <time/>
            </sub>
            <mul>
              <pi/>
              <time/>
            </mul>
          </sub>
          <mul>
            <pi/>
            <time/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <const value="1.7338097882691106"/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="285.6941048435129">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <sub>
                  <const value="1.9417996332457164"/>
                  <const value="1.2907598328481473"/>
                </sub>
                <mul>
                  <const value="0.8570282926191242"/>
                  <segment/>
                </mul>
              </add>
              <time/>
            </sub>
            <mul>
              <pi/>
              <time/>
            </mul>
          </sub>
          <mul>
            <div>
              <add>
                <add>
                  <const value="1.2659441143485748"/>
                  <const value="1.8040734789633561"/>
                </add>
                <sub>
                  <segment/>
                  <segment/>
                </sub>
              </add>
              <div>
                <pi/>
                <pi/>
              </div>
            </div>
            <time/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <div>
            <adf/>
            <const value="1.1972345463971779"/>
          </div>
        </sin>
        <const value="1.2845179982833694"/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="285.5502486604881">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <sub>
                  <const value="1.9417996332457164"/>
                  <const value="1.2907598328481473"/>
                </sub>
                <mul>
                  <const value="0.8822433806337524"/>
                  <segment/>
                </mul>
              </add>
              <time/>
            </sub>
            <mul>
              <pi/>
              <time/>
            </mul>
          </sub>
          <mul>
            <pi/>
            <time/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <const value="1.7338097882691106"/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="283.19411517227064">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <sub>
                  <const value="1.9417996332457164"/>
                  <const value="1.2907598328481473"/>
                </sub>
                <mul>
                  <const value="0.8822433806337524"/>
                  <segment/>
                </mul>
              </add>
              <time/>
            </sub>
            <mul>
              <pi/>
              <time/>
            </mul>
          </sub>
          <mul>
            <div>
              <add>
                <add>
                  <const value="1.2659441143485748"/>
                  <const value="1.8040734789633561"/>
                </add>
                <sub>
                  <segment/>
                  <segment/>
                </sub>
              </add>
              <div>
                <pi/>
                <pi/>
              </div>
            </div>
            <time/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <const value="1.7446490393860652"/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="275.5080088368529">
    <horizontal>
      <sin>
        <add>
          <div>
            <cos>
              <div>
                <cos>
                  <div>
                    <segment/>
                    <const value="1.5676373563350032"/>
                  </div>
                </cos>
                <mul>
                  <segment/>
                  <segment/>
                </mul>
              </div>
            </cos>
            <mul>
              <const value="1.9792205261047662"/>
              <segment/>
            </mul>
          </div>
          <sin>
            <sub>
              <mul>
                <time/>
                <add>
                  <pi/>
                  <pi/>
                </add>
              </mul>
              <mul>
                <const value="0.8570282926191242"/>
                <segment/>
              </mul>
            </sub>
          </sin>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <div>
            <adf/>
            <const value="1.7338097882691106"/>
          </div>
        </sin>
        <cos>
          <adf/>
        </cos>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="274.7096723785841">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <sub>
                  <const value="1.9417996332457164"/>
                  <const value="1.2907598328481473"/>
                </sub>
                <mul>
                  <const value="0.8570282926191242"/>
                  <segment/>
                </mul>
              </add>
              <time/>
            </sub>
            <mul>
              <pi/>
              <time/>
            </mul>
          </sub>
          <mul>
            <div>
              <add>
                <add>
                  <const value="1.2659441143485748"/>
                  <const value="1.8040734789633561"/>
                </add>
                <sub>
                  <segment/>
                  <segment/>
                </sub>
              </add>
              <div>
                <pi/>
                <pi/>
              </div>
            </div>
            <time/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <const value="1.7338097882691106"/>
      </div>
    </vertical>
  </genotype>
</population>
