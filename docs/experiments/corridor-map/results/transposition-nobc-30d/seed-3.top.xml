<population size="6">
  <genotype version="1" fitness="84.09025105316206" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <add>
                <time/>
                <add>
                  <const value="0.6665107311443963"/>
                  <const value="0.4910237661666059"/>
                </add>
              </add>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <add>
            <pi/>
            <const value="1.7218833291270939"/>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <lrf/>
          <pi/>
        </add>
      </mul>
    </vertical>
    <sensor orientation="-1.441136099723327" range="1.6477353013098448" threshold="0.6574934290856528"/>
  </genotype>
  <genotype version="1" fitness="84.09025105316206" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <add>
                <time/>
                <add>
                  <const value="0.6665107311443963"/>
                  <const value="0.4910237661666059"/>
                </add>
              </add>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <add>
            <pi/>
            <const value="1.7218833291270939"/>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <lrf/>
          <pi/>
        </add>
      </mul>
    </vertical>
    <sensor orientation="-1.441136099723327" range="1.6477353013098448" threshold="0.37520377584234055"/>
  </genotype>
  <genotype version="1" fitness="84.09025105316206" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <add>
                <time/>
                <add>
                  <const value="0.6665107311443963"/>
                  <const value="0.4910237661666059"/>
                </add>
              </add>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <add>
            <pi/>
            <const value="1.7218833291270939"/>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <lrf/>
          <pi/>
        </add>
      </mul>
    </vertical>
    <sensor orientation="-1.441136099723327" range="1.6477353013098448" threshold="0.3512346866467685"/>
  </genotype>
  <genotype version="1" fitness="84.09025105316206" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <add>
                <time/>
                <add>
                  <const value="0.6665107311443963"/>
                  <const value="0.4910237661666059"/>
                </add>
              </add>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <add>
            <pi/>
            <const value="1.7218833291270939"/>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <lrf/>
          <pi/>
        </add>
      </mul>
    </vertical>
    <sensor orientation="-1.441136099723327" range="1.6477353013098448" threshold="0.6166508926019104"/>
  </genotype>
  <genotype version="1" fitness="84.09025105316206" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <add>
                <time/>
                <add>
                  <const value="0.6665107311443963"/>
                  <const value="0.4910237661666059"/>
                </add>
              </add>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <add>
            <pi/>
            <const value="1.7218833291270939"/>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <lrf/>
          <pi/>
        </add>
      </mul>
    </vertical>
    <sensor orientation="-1.441136099723327" range="1.6477353013098448" threshold="0.6770883361194099"/>
  </genotype>
  <genotype version="1" fitness="83.09374505280255" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <add>
                <time/>
                <add>
                  <const value="0.6665107311443963"/>
                  <const value="0.4910237661666059"/>
                </add>
              </add>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <add>
            <pi/>
            <const value="1.7218833291270939"/>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <cos>
            <segment/>
          </cos>
          <add>
            <lrf/>
            <pi/>
          </add>
        </add>
      </mul>
    </vertical>
    <sensor orientation="0.02677176999742925" range="1.6477353013098448" threshold="0.38196529467717355"/>
  </genotype>
</population>
