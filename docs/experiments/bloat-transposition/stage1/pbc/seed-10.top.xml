<population size="6">
  <genotype version="1" fitness="102.22493094841546">
    <horizontal>
      <cos>
        <mul>
          <add>
            <const value="0.9926000313918564"/>
            <pi/>
          </add>
          <add>
            <time/>
            <segment/>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="88.65148065207579">
    <horizontal>
      <div>
        <sin>
          <cos>
            <mul>
              <add>
                <const value="1.4387528414924717"/>
                <pi/>
              </add>
              <add>
                <time/>
                <segment/>
              </add>
            </mul>
          </cos>
        </sin>
        <cos>
          <sub>
            <segment/>
            <time/>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="0.9275670675065002"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="83.98980339237164">
    <horizontal>
      <cos>
        <mul>
          <add>
            <const value="1.8888244298154107"/>
            <pi/>
          </add>
          <add>
            <time/>
            <segment/>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="80.80286631362517">
    <horizontal>
      <cos>
        <mul>
          <add>
            <const value="1.9219294643304716"/>
            <pi/>
          </add>
          <add>
            <time/>
            <segment/>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="79.75529666966834">
    <horizontal>
      <div>
        <sin>
          <cos>
            <mul>
              <add>
                <const value="1.8888244298154107"/>
                <pi/>
              </add>
              <add>
                <time/>
                <segment/>
              </add>
            </mul>
          </cos>
        </sin>
        <cos>
          <mul>
            <pi/>
            <const value="1.6202245808561428"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="0.9275670675065002"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="72.98361747746156">
    <horizontal>
      <cos>
        <mul>
          <mul>
            <pi/>
            <const value="1.9142273090538047"/>
          </mul>
          <add>
            <time/>
            <segment/>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <mul>
          <pi/>
          <time/>
        </mul>
      </cos>
    </vertical>
  </genotype>
</population>
