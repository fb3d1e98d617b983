<population size="6">
  <genotype version="1" fitness="99.53897318985364" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <div>
          <adf/>
          <lrf/>
        </div>
      </div>
    </vertical>
    <sensor orientation="-1.107953441294881" range="1.1274212358560554" threshold="0.5843154470270953"/>
  </genotype>
  <genotype version="1" fitness="90.88222326597405" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <div>
          <adf/>
          <lrf/>
        </div>
      </div>
    </vertical>
    <sensor orientation="-0.7290513721755472" range="1.1274212358560554" threshold="0.5843154470270953"/>
  </genotype>
  <genotype version="1" fitness="87.35651922435683" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <lrf/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
    <sensor orientation="-0.46929808681896623" range="0.34146502072946927" threshold="0.5843154470270953"/>
  </genotype>
  <genotype version="1" fitness="85.75566098879484" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
    <sensor orientation="-0.46929808681896623" range="1.0218628514201067" threshold="0.5843154470270953"/>
  </genotype>
  <genotype version="1" fitness="85.75566098879484" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
    <sensor orientation="1.024205389401053" range="1.1274212358560554" threshold="0.5843154470270953"/>
  </genotype>
  <genotype version="1" fitness="85.75566098879484" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
    <sensor orientation="0.9274320260721876" range="1.501920447351749" threshold="0.5790108364009404"/>
  </genotype>
</population>
