<population size="6">
  <genotype version="1" fitness="87.26484838539464" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <time/>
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
            <sin>
              <time/>
            </sin>
            <div>
              <lrf/>
              <segment/>
            </div>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <const value="0.43855032447727393"/>
        </cos>
        <sub>
          <mul>
            <cos>
              <const value="0.43855032447727393"/>
            </cos>
            <sub>
              <mul>
                <time/>
                <adf/>
              </mul>
              <sin>
                <const value="0.13014351346980702"/>
              </sin>
            </sub>
          </mul>
          <sin>
            <const value="0.43855032447727393"/>
          </sin>
        </sub>
      </mul>
    </vertical>
    <sensor orientation="0.9044292761890067" range="0.8271641928130521" threshold="0.25478421764161274"/>
  </genotype>
  <genotype version="1" fitness="87.14209550595885" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <cos>
            <sin>
              <add>
                <pi/>
                <segment/>
              </add>
            </sin>
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <const value="0.43855032447727393"/>
        </cos>
        <sub>
          <mul>
            <cos>
              <const value="0.43855032447727393"/>
            </cos>
            <sub>
              <mul>
                <time/>
                <adf/>
              </mul>
              <sin>
                <const value="0.13014351346980702"/>
              </sin>
            </sub>
          </mul>
          <sin>
            <const value="0.43855032447727393"/>
          </sin>
        </sub>
      </mul>
    </vertical>
    <sensor orientation="0.919937232461514" range="0.41992428786491787" threshold="0.44231592389251523"/>
  </genotype>
  <genotype version="1" fitness="87.14209550595885" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <cos>
            <sin>
              <add>
                <pi/>
                <segment/>
              </add>
            </sin>
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <const value="0.43855032447727393"/>
        </cos>
        <sub>
          <mul>
            <cos>
              <const value="0.43855032447727393"/>
            </cos>
            <sub>
              <mul>
                <time/>
                <adf/>
              </mul>
              <sin>
                <const value="0.13014351346980702"/>
              </sin>
            </sub>
          </mul>
          <sin>
            <const value="0.43855032447727393"/>
          </sin>
        </sub>
      </mul>
    </vertical>
    <sensor orientation="0.919937232461514" range="1.8404501634631876" threshold="0.005441951001864373"/>
  </genotype>
  <genotype version="1" fitness="87.14209550595885" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <cos>
            <sin>
              <add>
                <pi/>
                <segment/>
              </add>
            </sin>
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <const value="0.43855032447727393"/>
        </cos>
        <sub>
          <mul>
            <cos>
              <const value="0.43855032447727393"/>
            </cos>
            <sub>
              <mul>
                <time/>
                <adf/>
              </mul>
              <sin>
                <const value="0.13014351346980702"/>
              </sin>
            </sub>
          </mul>
          <sin>
            <const value="0.43855032447727393"/>
          </sin>
        </sub>
      </mul>
    </vertical>
    <sensor orientation="0.919937232461514" range="0.41992428786491787" threshold="0.005441951001864373"/>
  </genotype>
  <genotype version="1" fitness="87.14209550595885" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <cos>
            <sin>
              <add>
                <pi/>
                <segment/>
              </add>
            </sin>
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <const value="0.43855032447727393"/>
        </cos>
        <sub>
          <mul>
            <cos>
              <const value="0.43855032447727393"/>
            </cos>
            <sub>
              <mul>
                <time/>
                <adf/>
              </mul>
              <sin>
                <const value="0.13014351346980702"/>
              </sin>
            </sub>
          </mul>
          <sin>
            <const value="0.43855032447727393"/>
          </sin>
        </sub>
      </mul>
    </vertical>
    <sensor orientation="1.4900679787382023" range="1.0873055967795484" threshold="0.654765543293063"/>
  </genotype>
  <genotype version="1" fitness="87.14209550595885" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <cos>
            <sin>
              <add>
                <pi/>
                <segment/>
              </add>
            </sin>
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <const value="0.43855032447727393"/>
        </cos>
        <sub>
          <mul>
            <cos>
              <const value="0.43855032447727393"/>
            </cos>
            <sub>
              <mul>
                <time/>
                <adf/>
              </mul>
              <sin>
                <const value="0.13014351346980702"/>
              </sin>
            </sub>
          </mul>
          <sin>
            <const value="0.43855032447727393"/>
          </sin>
        </sub>
      </mul>
    </vertical>
    <sensor orientation="0.919937232461514" range="1.8404501634631876" threshold="0.7447863976695167"/>
  </genotype>
</population>
