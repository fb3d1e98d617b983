<population size="6">
  <genotype version="1" fitness="126.90864683108276">
    <horizontal>
      <sin>
        <div>
          <div>
            <sub>
              <sin>
                <const value="1.6446567281081692"/>
              </sin>
              <time/>
            </sub>
            <cos>
              <pi/>
            </cos>
          </div>
          <cos>
            <const value="1.4595108647899961"/>
          </cos>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <segment/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="99.01547250254475">
    <horizontal>
      <sin>
        <div>
          <div>
            <sub>
              <sin>
                <const value="1.6446567281081692"/>
              </sin>
              <time/>
            </sub>
            <cos>
              <sin>
                <const value="0.8378073018263703"/>
              </sin>
            </cos>
          </div>
          <cos>
            <const value="1.4595108647899961"/>
          </cos>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <segment/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="54.05134507753692">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <sin>
              <const value="0.8378073018263703"/>
            </sin>
          </cos>
          <add>
            <add>
              <const value="0.1687970238290908"/>
              <time/>
            </add>
            <add>
              <const value="1.8759183204020633"/>
              <segment/>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="53.7460355598254">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <sin>
              <const value="0.8378073018263703"/>
            </sin>
          </cos>
          <add>
            <add>
              <const value="1.8759183204020633"/>
              <time/>
            </add>
            <add>
              <const value="1.8759183204020633"/>
              <segment/>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="47.55983871325335">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <sub>
              <pi/>
              <time/>
            </sub>
          </cos>
          <add>
            <add>
              <div>
                <const value="1.8343355463857045"/>
                <segment/>
              </div>
              <sin>
                <const value="0.9809096672643909"/>
              </sin>
            </add>
            <add>
              <const value="1.8759183204020633"/>
              <segment/>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <time/>
        </cos>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="47.479536410332024">
    <horizontal>
      <sin>
        <div>
          <div>
            <segment/>
            <time/>
          </div>
          <cos>
            <mul>
              <cos>
                <sub>
                  <pi/>
                  <time/>
                </sub>
              </cos>
              <add>
                <add>
                  <const value="0.1687970238290908"/>
                  <time/>
                </add>
                <add>
                  <const value="1.8759183204020633"/>
                  <segment/>
                </add>
              </add>
            </mul>
          </cos>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <segment/>
      </div>
    </vertical>
  </genotype>
</population>
