<population size="6">
  <genotype version="1" fitness="77.73095412550772" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <pi/>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <pi/>
          <sub>
            <segment/>
            <sin>
              <add>
                <const value="1.246896564854939"/>
                <pi/>
              </add>
            </sin>
          </sub>
        </add>
      </mul>
    </vertical>
    <sensor orientation="-1.2035171188915847" range="1.1817607189417783" threshold="0.29750010508818286"/>
  </genotype>
  <genotype version="1" fitness="77.73095412550772" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <pi/>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <pi/>
          <sub>
            <segment/>
            <sin>
              <add>
                <const value="1.246896564854939"/>
                <pi/>
              </add>
            </sin>
          </sub>
        </add>
      </mul>
    </vertical>
    <sensor orientation="-1.2035171188915847" range="1.1817607189417783" threshold="0.1462004155109165"/>
  </genotype>
  <genotype version="1" fitness="77.73095412550772" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <pi/>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <pi/>
          <sub>
            <segment/>
            <sin>
              <add>
                <const value="1.246896564854939"/>
                <pi/>
              </add>
            </sin>
          </sub>
        </add>
      </mul>
    </vertical>
    <sensor orientation="-0.23921485063112335" range="1.0995701033867704" threshold="0.33609739621108153"/>
  </genotype>
  <genotype version="1" fitness="77.73095412550772" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <pi/>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <pi/>
          <sub>
            <segment/>
            <sin>
              <add>
                <const value="1.246896564854939"/>
                <pi/>
              </add>
            </sin>
          </sub>
        </add>
      </mul>
    </vertical>
    <sensor orientation="0.9341166147407955" range="1.1817607189417783" threshold="0.29750010508818286"/>
  </genotype>
  <genotype version="1" fitness="77.73095412550772" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <pi/>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <pi/>
          <sub>
            <segment/>
            <sin>
              <add>
                <const value="1.246896564854939"/>
                <pi/>
              </add>
            </sin>
          </sub>
        </add>
      </mul>
    </vertical>
    <sensor orientation="-1.2035171188915847" range="1.4943803500830741" threshold="0.6557441233714323"/>
  </genotype>
  <genotype version="1" fitness="77.73095412550772" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <pi/>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <pi/>
          <sub>
            <segment/>
            <sin>
              <add>
                <const value="1.246896564854939"/>
                <pi/>
              </add>
            </sin>
          </sub>
        </add>
      </mul>
    </vertical>
    <sensor orientation="-1.2035171188915847" range="0.45129263226008987" threshold="0.33609739621108153"/>
  </genotype>
</population>
