<population size="6">
  <genotype version="1" fitness="100.55635330451918" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <time/>
            <const value="1.6497990722921243"/>
          </add>
          <sub>
            <sub>
              <segment/>
              <time/>
            </sub>
            <mul>
              <time/>
              <const value="1.4843151138431525"/>
            </mul>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <add>
          <adf/>
          <pi/>
        </add>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="90.53135347529263" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <segment/>
            <time/>
          </sub>
          <mul>
            <time/>
            <const value="1.4843151138431525"/>
          </mul>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <div>
            <mul>
              <sub>
                <cos>
                  <const value="1.093912967514553"/>
                </cos>
                <add>
                  <segment/>
                  <adf/>
                </add>
              </sub>
              <div>
                <segment/>
                <time/>
              </div>
            </mul>
            <sin>
              <mul>
                <pi/>
                <cos>
                  <pi/>
                </cos>
              </mul>
            </sin>
          </div>
        </cos>
        <mul>
          <sin>
            <sub>
              <adf/>
              <const value="0.1567289050103835"/>
            </sub>
          </sin>
          <mul>
            <const value="1.4932119432652844"/>
            <const value="1.6694203851207532"/>
          </mul>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="90.53135347529263" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <segment/>
            <time/>
          </sub>
          <mul>
            <time/>
            <const value="1.4843151138431525"/>
          </mul>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <div>
            <mul>
              <sub>
                <adf/>
                <const value="0.1567289050103835"/>
              </sub>
              <div>
                <const value="1.3001906280744495"/>
                <time/>
              </div>
            </mul>
            <sin>
              <mul>
                <pi/>
                <cos>
                  <pi/>
                </cos>
              </mul>
            </sin>
          </div>
        </cos>
        <mul>
          <sin>
            <sub>
              <adf/>
              <const value="0.1567289050103835"/>
            </sub>
          </sin>
          <mul>
            <const value="1.4932119432652844"/>
            <const value="1.6694203851207532"/>
          </mul>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="83.70431032843555" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <add>
            <time/>
            <const value="1.6497990722921243"/>
          </add>
          <sub>
            <segment/>
            <time/>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <div>
            <mul>
              <sub>
                <cos>
                  <const value="1.093912967514553"/>
                </cos>
                <add>
                  <segment/>
                  <adf/>
                </add>
              </sub>
              <div>
                <segment/>
                <time/>
              </div>
            </mul>
            <sin>
              <mul>
                <pi/>
                <cos>
                  <pi/>
                </cos>
              </mul>
            </sin>
          </div>
        </cos>
        <mul>
          <sin>
            <sub>
              <adf/>
              <const value="0.1567289050103835"/>
            </sub>
          </sin>
          <mul>
            <const value="1.4932119432652844"/>
            <const value="1.6694203851207532"/>
          </mul>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="74.63116697949435" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <time/>
            <const value="1.2464757695093347"/>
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
  <genotype version="1" fitness="73.75178174202303" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <time/>
            <const value="0.8941824982071644"/>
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
</population>
