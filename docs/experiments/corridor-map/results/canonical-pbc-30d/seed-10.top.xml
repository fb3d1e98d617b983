<population size="6">
  <genotype version="1" fitness="93.1467824973802" gait="sidewinding">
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
            <const value="0.5412447650023362"/>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <adf/>
        <lrf/>
      </sub>
    </vertical>
    <sensor orientation="-1.3333518075172093" range="0.36946816552722317" threshold="0.4972975540565151"/>
  </genotype>
  <genotype version="1" fitness="93.1467824973802" gait="sidewinding">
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
            <const value="0.5412447650023362"/>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <adf/>
        <lrf/>
      </sub>
    </vertical>
    <sensor orientation="-1.3333518075172093" range="0.36946816552722317" threshold="0.449614479034084"/>
  </genotype>
  <genotype version="1" fitness="86.42725416438158" gait="sidewinding">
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
            <const value="0.5412447650023362"/>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <adf/>
        <lrf/>
      </sub>
    </vertical>
    <sensor orientation="0.29100264838964884" range="1.009365432883639" threshold="0.6506590913706262"/>
  </genotype>
  <genotype version="1" fitness="86.31036800465412" gait="sidewinding">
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
            <const value="0.5412447650023362"/>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <adf/>
        <lrf/>
      </sub>
    </vertical>
    <sensor orientation="-0.7587439037542483" range="0.36946816552722317" threshold="0.6506590913706262"/>
  </genotype>
  <genotype version="1" fitness="86.31036800465412" gait="sidewinding">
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
            <const value="0.5412447650023362"/>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <adf/>
        <lrf/>
      </sub>
    </vertical>
    <sensor orientation="-0.7587439037542483" range="0.36946816552722317" threshold="0.29908760477767027"/>
  </genotype>
  <genotype version="1" fitness="86.31036800465412" gait="sidewinding">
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
            <const value="0.5412447650023362"/>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <adf/>
        <lrf/>
      </sub>
    </vertical>
    <sensor orientation="-0.7587439037542483" range="0.36946816552722317" threshold="0.126340723580887"/>
  </genotype>
</population>
