<population size="6">
  <genotype version="1" fitness="106.97110404045237" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <add>
            <div>
              <time/>
              <div>
                <const value="0.3332947195352556"/>
                <cos>
                  <const value="0.08351521078524748"/>
                </cos>
              </div>
            </div>
            <mul>
              <time/>
              <const value="1.9474741059803102"/>
            </mul>
          </add>
          <add>
            <div>
              <time/>
              <const value="0.7057341149807907"/>
            </div>
            <add>
              <mul>
                <sin>
                  <sin>
                    <const value="1.7493861687672105"/>
                  </sin>
                </sin>
                <const value="0.06516062049922366"/>
              </mul>
              <segment/>
            </add>
          </add>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="103.53196839363316" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <add>
            <div>
              <time/>
              <div>
                <const value="0.3332947195352556"/>
                <cos>
                  <const value="0.08351521078524748"/>
                </cos>
              </div>
            </div>
            <mul>
              <const value="1.8563351575390679"/>
              <segment/>
            </mul>
          </add>
          <add>
            <div>
              <time/>
              <const value="0.7057341149807907"/>
            </div>
            <add>
              <mul>
                <sin>
                  <sin>
                    <segment/>
                  </sin>
                </sin>
                <div>
                  <cos>
                    <mul>
                      <time/>
                      <const value="0.8902306392326058"/>
                    </mul>
                  </cos>
                  <add>
                    <sin>
                      <segment/>
                    </sin>
                    <segment/>
                  </add>
                </div>
              </mul>
              <segment/>
            </add>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <cos>
          <const value="0.8735610137311078"/>
        </cos>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="98.7641774082076" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <add>
            <div>
              <time/>
              <div>
                <const value="0.3332947195352556"/>
                <cos>
                  <const value="0.08351521078524748"/>
                </cos>
              </div>
            </div>
            <mul>
              <const value="1.8563351575390679"/>
              <segment/>
            </mul>
          </add>
          <add>
            <div>
              <time/>
              <const value="0.7057341149807907"/>
            </div>
            <add>
              <mul>
                <sin>
                  <sin>
                    <segment/>
                  </sin>
                </sin>
                <const value="0.06516062049922366"/>
              </mul>
              <segment/>
            </add>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <cos>
          <const value="0.8735610137311078"/>
        </cos>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="93.58814882846256" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <div>
              <time/>
              <div>
                <const value="0.3332947195352556"/>
                <cos>
                  <const value="0.08351521078524748"/>
                </cos>
              </div>
            </div>
            <mul>
              <const value="1.8563351575390679"/>
              <segment/>
            </mul>
          </add>
          <add>
            <div>
              <time/>
              <const value="0.7057341149807907"/>
            </div>
            <add>
              <pi/>
              <segment/>
            </add>
          </add>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="77.48810962316742" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <add>
            <div>
              <time/>
              <pi/>
            </div>
            <mul>
              <const value="1.8563351575390679"/>
              <segment/>
            </mul>
          </add>
          <add>
            <div>
              <time/>
              <const value="0.7057341149807907"/>
            </div>
            <add>
              <time/>
              <time/>
            </add>
          </add>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <cos>
          <sin>
            <pi/>
          </sin>
        </cos>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="74.79538213776647" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <add>
            <div>
              <time/>
              <pi/>
            </div>
            <mul>
              <const value="1.8563351575390679"/>
              <segment/>
            </mul>
          </add>
          <add>
            <div>
              <time/>
              <const value="0.7057341149807907"/>
            </div>
            <add>
              <time/>
              <time/>
            </add>
          </add>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <add>
              <const value="0.05655290007216496"/>
              <pi/>
            </add>
          </sub>
          <adf/>
        </mul>
        <cos>
          <sin>
            <pi/>
          </sin>
        </cos>
      </div>
    </vertical>
  </genotype>
</population>
