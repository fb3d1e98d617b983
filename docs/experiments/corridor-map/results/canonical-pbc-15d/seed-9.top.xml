<population size="6">
  <genotype version="1" fitness="80.68901483249437" gait="rolling">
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
            <const value="0.26983460324945097"/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <mul>
              <mul>
                <cos>
                  <time/>
                </cos>
                <lrf/>
              </mul>
              <pi/>
            </mul>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.3603333773867399" range="1.0588731769868793" threshold="0.2508230579424681"/>
  </genotype>
  <genotype version="1" fitness="80.68901483249437" gait="rolling">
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
            <const value="0.26983460324945097"/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <mul>
              <mul>
                <cos>
                  <time/>
                </cos>
                <lrf/>
              </mul>
              <pi/>
            </mul>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.3603333773867399" range="1.0588731769868793" threshold="0.19966235853275022"/>
  </genotype>
  <genotype version="1" fitness="80.20152232005273" gait="rolling">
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
            <const value="0.26983460324945097"/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <mul>
              <mul>
                <cos>
                  <time/>
                </cos>
                <lrf/>
              </mul>
              <pi/>
            </mul>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.3603333773867399" range="1.8923557569414964" threshold="0.44281364296054004"/>
  </genotype>
  <genotype version="1" fitness="78.33211128066348" gait="rolling">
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
            <const value="0.26983460324945097"/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <mul>
              <mul>
                <cos>
                  <time/>
                </cos>
                <lrf/>
              </mul>
              <pi/>
            </mul>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.3603333773867399" range="1.8923557569414964" threshold="0.2508230579424681"/>
  </genotype>
  <genotype version="1" fitness="77.89086017100001" gait="rolling">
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
            <const value="0.26983460324945097"/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <mul>
              <mul>
                <cos>
                  <time/>
                </cos>
                <lrf/>
              </mul>
              <pi/>
            </mul>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.486757037956778" range="0.9514566944628607" threshold="0.19966235853275022"/>
  </genotype>
  <genotype version="1" fitness="76.36565853461096" gait="rolling">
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
            <const value="0.26983460324945097"/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <mul>
              <mul>
                <cos>
                  <time/>
                </cos>
                <lrf/>
              </mul>
              <pi/>
            </mul>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.486757037956778" range="1.0875067184021028" threshold="0.3672539219152536"/>
  </genotype>
</population>
