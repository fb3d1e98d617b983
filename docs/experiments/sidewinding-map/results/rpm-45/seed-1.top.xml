<population size="6">
  <genotype version="1" fitness="190.4351308029046" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <div>
            <pi/>
            <segment/>
          </div>
          <mul>
            <sub>
              <time/>
              <segment/>
            </sub>
            <div>
              <const value="1.9371800553512861"/>
              <const value="0.3813610949760575"/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <cos>
            <add>
              <cos>
                <const value="0.041831320933653826"/>
              </cos>
              <cos>
                <const value="0.041831320933653826"/>
              </cos>
            </add>
          </cos>
          <add>
            <cos>
              <const value="0.041831320933653826"/>
            </cos>
            <cos>
              <const value="0.041831320933653826"/>
            </cos>
          </add>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="186.99175753695366" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <div>
            <pi/>
            <segment/>
          </div>
          <mul>
            <sub>
              <time/>
              <segment/>
            </sub>
            <div>
              <const value="1.9371800553512861"/>
              <const value="0.3813610949760575"/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <const value="0.16470071716458823"/>
          <pi/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="185.92355976642804" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <div>
            <pi/>
            <segment/>
          </div>
          <mul>
            <sub>
              <time/>
              <segment/>
            </sub>
            <div>
              <const value="1.9371800553512861"/>
              <const value="0.3813610949760575"/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <const value="0.3475577434594703"/>
          <pi/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="181.9658961099582" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <div>
            <pi/>
            <segment/>
          </div>
          <mul>
            <sub>
              <time/>
              <segment/>
            </sub>
            <div>
              <const value="1.9371800553512861"/>
              <const value="0.3813610949760575"/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <cos>
            <segment/>
          </cos>
          <pi/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="181.55995210289822" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <div>
            <pi/>
            <segment/>
          </div>
          <mul>
            <sub>
              <time/>
              <segment/>
            </sub>
            <div>
              <const value="1.9371800553512861"/>
              <const value="0.3813610949760575"/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="177.6083108750639" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <div>
            <sub>
              <time/>
              <segment/>
            </sub>
            <segment/>
          </div>
          <mul>
            <sub>
              <time/>
              <segment/>
            </sub>
            <div>
              <const value="1.9371800553512861"/>
              <const value="0.3813610949760575"/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
</population>
