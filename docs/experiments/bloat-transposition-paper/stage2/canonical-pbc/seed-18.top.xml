<population size="6">
  <genotype version="1" fitness="78.23211801612975" gait="rolling">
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
      <mul>
        <div>
          <pi/>
          <lrf/>
        </div>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.8851735845690603" range="0.9922623143493642" threshold="0.37334763257672177"/>
  </genotype>
  <genotype version="1" fitness="78.23211801612975" gait="rolling">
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
      <mul>
        <div>
          <pi/>
          <lrf/>
        </div>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.8851735845690603" range="0.9922623143493642" threshold="0.35431944812480115"/>
  </genotype>
  <genotype version="1" fitness="76.78442544641365" gait="rolling">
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
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <segment/>
          </cos>
          <add>
            <lrf/>
            <segment/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.11920574174853371" range="1.0956661685173619" threshold="0.7708878176211077"/>
  </genotype>
  <genotype version="1" fitness="76.78442544641365" gait="rolling">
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
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <segment/>
          </cos>
          <add>
            <lrf/>
            <segment/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.11920574174853371" range="1.0956661685173619" threshold="0.7708878176211077"/>
  </genotype>
  <genotype version="1" fitness="73.50146142278653" gait="rolling">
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
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <segment/>
          </cos>
          <add>
            <lrf/>
            <segment/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.11920574174853371" range="1.0956661685173619" threshold="0.3735393115315589"/>
  </genotype>
  <genotype version="1" fitness="71.93907922491975" gait="rolling">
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
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <segment/>
          </cos>
          <add>
            <lrf/>
            <segment/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.11920574174853371" range="1.0956661685173619" threshold="0.7708878176211077"/>
  </genotype>
</population>
