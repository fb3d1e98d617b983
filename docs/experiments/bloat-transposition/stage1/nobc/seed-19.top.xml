<population size="6">
  <genotype version="1" fitness="103.70482303545435">
    <horizontal>
      <cos>
        <sub>
          <add>
            <time/>
            <segment/>
          </add>
          <add>
            <mul>
              <sin>
                <sin>
                  <time/>
                </sin>
              </sin>
              <cos>
                <sin>
                  <const value="1.082236076917251"/>
                </sin>
              </cos>
            </mul>
            <sub>
              <const value="0.9448912112140024"/>
              <add>
                <segment/>
                <segment/>
              </add>
            </sub>
          </add>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="89.4242711580374">
    <horizontal>
      <cos>
        <add>
          <time/>
          <mul>
            <time/>
            <segment/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <mul>
          <segment/>
          <cos>
            <time/>
          </cos>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="86.93001842835558">
    <horizontal>
      <cos>
        <add>
          <time/>
          <mul>
            <time/>
            <segment/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <mul>
          <segment/>
          <cos>
            <pi/>
          </cos>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="86.92996345276764">
    <horizontal>
      <cos>
        <add>
          <time/>
          <mul>
            <time/>
            <segment/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <segment/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="84.87117590375695">
    <horizontal>
      <cos>
        <add>
          <time/>
          <mul>
            <add>
              <time/>
              <segment/>
            </add>
            <cos>
              <sub>
                <const value="1.699745862269126"/>
                <const value="1.5879738311847393"/>
              </sub>
            </cos>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <adf/>
        </sin>
        <const value="0.3917328341558466"/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="81.56466194477153">
    <horizontal>
      <cos>
        <add>
          <div>
            <sub>
              <time/>
              <const value="0.3740769876036354"/>
            </sub>
            <cos>
              <const value="0.4049658630921855"/>
            </cos>
          </div>
          <mul>
            <add>
              <time/>
              <segment/>
            </add>
            <cos>
              <sub>
                <const value="1.699745862269126"/>
                <const value="1.5879738311847393"/>
              </sub>
            </cos>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
