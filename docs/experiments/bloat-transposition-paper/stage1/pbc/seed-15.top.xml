<population size="6">
  <genotype version="1" fitness="100.95477034625593" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <add>
              <add>
                <const value="1.8184128118570342"/>
                <cos>
                  <const value="0.4388535623262315"/>
                </cos>
              </add>
              <time/>
            </add>
            <time/>
          </add>
          <sub>
            <segment/>
            <time/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="98.17395058600452" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <add>
              <add>
                <time/>
                <cos>
                  <const value="1.029389206336389"/>
                </cos>
              </add>
              <time/>
            </add>
            <time/>
          </add>
          <sub>
            <segment/>
            <const value="1.0442363289076"/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="97.83265642818886" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <add>
              <add>
                <pi/>
                <time/>
              </add>
              <time/>
            </add>
            <time/>
          </add>
          <sub>
            <segment/>
            <const value="1.0442363289076"/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="74.37292580635166" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <add>
              <add>
                <const value="1.8184128118570342"/>
                <sub>
                  <div>
                    <segment/>
                    <time/>
                  </div>
                  <sub>
                    <segment/>
                    <segment/>
                  </sub>
                </sub>
              </add>
              <time/>
            </add>
            <time/>
          </add>
          <sub>
            <segment/>
            <const value="1.0442363289076"/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="74.01781061223576" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <add>
              <add>
                <const value="1.8184128118570342"/>
                <sub>
                  <div>
                    <pi/>
                    <const value="1.7980980990621411"/>
                  </div>
                  <sub>
                    <segment/>
                    <segment/>
                  </sub>
                </sub>
              </add>
              <time/>
            </add>
            <time/>
          </add>
          <sub>
            <segment/>
            <const value="1.0442363289076"/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="73.03084423776541" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <add>
              <add>
                <const value="1.8184128118570342"/>
                <cos>
                  <const value="0.4388535623262315"/>
                </cos>
              </add>
              <time/>
            </add>
            <time/>
          </add>
          <sub>
            <segment/>
            <const value="1.0442363289076"/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
</population>
