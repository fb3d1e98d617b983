<population size="6">
  <genotype version="1" fitness="266.1356838010254" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <time/>
              <segment/>
            </add>
            <cos>
              <const value="1.9093667484588364"/>
            </cos>
          </div>
          <time/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <mul>
            <adf/>
            <const value="1.683035174910018"/>
          </mul>
          <const value="0.1977050479088267"/>
        </mul>
        <sub>
          <mul>
            <const value="0.9317341632669527"/>
            <sin>
              <adf/>
            </sin>
          </mul>
          <adf/>
        </sub>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="266.1356838010254" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <segment/>
              <time/>
            </add>
            <cos>
              <const value="1.9093667484588364"/>
            </cos>
          </div>
          <time/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <mul>
            <adf/>
            <const value="1.683035174910018"/>
          </mul>
          <const value="0.1977050479088267"/>
        </mul>
        <sub>
          <mul>
            <const value="0.9317341632669527"/>
            <sin>
              <adf/>
            </sin>
          </mul>
          <adf/>
        </sub>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="265.58555033112617" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <add>
                <time/>
                <div>
                  <mul>
                    <pi/>
                    <pi/>
                  </mul>
                  <pi/>
                </div>
              </add>
              <segment/>
            </add>
            <cos>
              <const value="1.9093667484588364"/>
            </cos>
          </div>
          <add>
            <time/>
            <pi/>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <mul>
            <adf/>
            <const value="1.683035174910018"/>
          </mul>
          <const value="0.1977050479088267"/>
        </mul>
        <sub>
          <mul>
            <const value="0.9317341632669527"/>
            <sin>
              <adf/>
            </sin>
          </mul>
          <adf/>
        </sub>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="261.44334915079827" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <time/>
              <segment/>
            </add>
            <cos>
              <const value="1.9093667484588364"/>
            </cos>
          </div>
          <add>
            <time/>
            <pi/>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <mul>
            <adf/>
            <const value="1.3871834922176278"/>
          </mul>
          <div>
            <const value="0.7251779249290076"/>
            <const value="1.9060602479018514"/>
          </div>
        </mul>
        <mul>
          <add>
            <div>
              <pi/>
              <adf/>
            </div>
            <time/>
          </add>
          <sin>
            <pi/>
          </sin>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="261.4431988956984" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <time/>
              <segment/>
            </add>
            <cos>
              <const value="1.9093667484588364"/>
            </cos>
          </div>
          <add>
            <time/>
            <pi/>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <mul>
            <adf/>
            <const value="1.3871834922176278"/>
          </mul>
          <div>
            <const value="0.7251779249290076"/>
            <const value="1.9060602479018514"/>
          </div>
        </mul>
        <mul>
          <time/>
          <sin>
            <pi/>
          </sin>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="261.4431788753712" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <time/>
              <segment/>
            </add>
            <cos>
              <const value="1.9093667484588364"/>
            </cos>
          </div>
          <add>
            <time/>
            <pi/>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <mul>
            <adf/>
            <const value="1.3871834922176278"/>
          </mul>
          <div>
            <const value="0.7251779249290076"/>
            <const value="1.9060602479018514"/>
          </div>
        </mul>
        <mul>
          <const value="1.222055493704183"/>
          <sin>
            <pi/>
          </sin>
        </mul>
      </sub>
    </vertical>
  </genotype>
</population>
