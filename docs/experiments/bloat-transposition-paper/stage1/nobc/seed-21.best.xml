<genotype version="1" fitness="106.97110404045237" generation="11" gait="rolling" sidewinding_index="0.7766">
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
