<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <add>
          <add>
            <segment/>
            <pi/>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.7015510328159882"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-1.4831792049642207" range="1.8833097883447165" threshold="0.3104197286129685"/>
  </genotype>
  <genotype version="1" fitness="115.00504588992312">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <sin>
              <time/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.7015510328159882"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.4533976744533663" range="1.8833097883447165" threshold="0.3175228208405195"/>
  </genotype>
  <genotype version="1" fitness="115.00504588992312">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <sin>
              <time/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.7015510328159882"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.4533976744533663" range="1.8833097883447165" threshold="0.0559665641255639"/>
  </genotype>
  <genotype version="1" fitness="115.00504588992312">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <sin>
              <time/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.7015510328159882"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.4533976744533663" range="1.8833097883447165" threshold="0.18232880745054317"/>
  </genotype>
  <genotype version="1" fitness="115.00504588992312">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <sin>
              <time/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.7015510328159882"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.4533976744533663" range="1.8833097883447165" threshold="0.1810672052044099"/>
  </genotype>
  <genotype version="1" fitness="115.00504588992312">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <sin>
              <time/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.7015510328159882"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="1.1622578728448105" range="0.249934118257287" threshold="0.5767515104441261"/>
  </genotype>
</population>
