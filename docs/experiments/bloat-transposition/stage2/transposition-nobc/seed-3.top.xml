<population size="6">
  <genotype version="1" fitness="102.75179509957913">
    <horizontal>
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
                <segment/>
              </add>
              <add>
                <mul>
                  <time/>
                  <mul>
                    <time/>
                    <const value="0.15724653974105962"/>
                  </mul>
                </mul>
                <div>
                  <add>
                    <sin>
                      <const value="1.588340011453199"/>
                    </sin>
                    <mul>
                      <lrf/>
                      <const value="1.1337031875765944"/>
                    </mul>
                  </add>
                  <const value="1.2349853181169226"/>
                </div>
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
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-1.213685144091103" range="1.358277642071165" threshold="0.306621949901802"/>
  </genotype>
  <genotype version="1" fitness="100.13430350398549">
    <horizontal>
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
                <segment/>
              </add>
              <add>
                <mul>
                  <time/>
                  <mul>
                    <time/>
                    <const value="0.15724653974105962"/>
                  </mul>
                </mul>
                <div>
                  <pi/>
                  <const value="1.2349853181169226"/>
                </div>
              </add>
            </add>
          </add>
          <cos>
            <div>
              <lrf/>
              <const value="1.2349853181169226"/>
            </div>
          </cos>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.7914265399887316" range="0.8433335619417578" threshold="0.7622162943910464"/>
  </genotype>
  <genotype version="1" fitness="99.74040876837235">
    <horizontal>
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
                <segment/>
              </add>
              <add>
                <mul>
                  <time/>
                  <mul>
                    <time/>
                    <const value="0.15724653974105962"/>
                  </mul>
                </mul>
                <div>
                  <pi/>
                  <const value="1.2349853181169226"/>
                </div>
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
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-1.213685144091103" range="0.6864196682452809" threshold="0.40584679038448107"/>
  </genotype>
  <genotype version="1" fitness="99.74040876837235">
    <horizontal>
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
                <segment/>
              </add>
              <add>
                <mul>
                  <time/>
                  <mul>
                    <time/>
                    <const value="0.15724653974105962"/>
                  </mul>
                </mul>
                <div>
                  <pi/>
                  <const value="1.2349853181169226"/>
                </div>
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
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-1.213685144091103" range="0.6864196682452809" threshold="0.306621949901802"/>
  </genotype>
  <genotype version="1" fitness="99.74040876837235">
    <horizontal>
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
                <segment/>
              </add>
              <add>
                <mul>
                  <time/>
                  <mul>
                    <time/>
                    <const value="0.15724653974105962"/>
                  </mul>
                </mul>
                <div>
                  <pi/>
                  <const value="1.2349853181169226"/>
                </div>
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
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-1.5650166516298758" range="0.5344973316818366" threshold="0.17034109276164833"/>
  </genotype>
  <genotype version="1" fitness="99.74040876837235">
    <horizontal>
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
                <segment/>
              </add>
              <add>
                <mul>
                  <time/>
                  <mul>
                    <time/>
                    <const value="0.15724653974105962"/>
                  </mul>
                </mul>
                <div>
                  <pi/>
                  <const value="1.2349853181169226"/>
                </div>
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
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.6703403175943854" range="1.8116719645295634" threshold="0.3475223642291297"/>
  </genotype>
</population>
