<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <sub>
              <add>
                <mul>
                  <cos>
                    <pi/>
                  </cos>
                  <const value="0.3747977553195978"/>
                </mul>
                <time/>
              </add>
              <cos>
                <pi/>
              </cos>
            </sub>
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
        <pi/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="110.72982718436563">
    <horizontal>
      <cos>
        <add>
          <add>
            <time/>
            <segment/>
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
        <const value="1.7927632763013857"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="110.72982718436563">
    <horizontal>
      <cos>
        <add>
          <add>
            <segment/>
            <time/>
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
        <const value="1.7927632763013857"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="104.08581760364912">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <sub>
              <add>
                <mul>
                  <cos>
                    <pi/>
                  </cos>
                  <const value="0.3747977553195978"/>
                </mul>
                <time/>
              </add>
              <cos>
                <pi/>
              </cos>
            </sub>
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
        <time/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="102.93626818963487">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <sin>
              <const value="1.4880510388193862"/>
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
        <adf/>
        <mul>
          <const value="0.9741511975912507"/>
          <pi/>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="99.45212621300035">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.15634177638391544"/>
            </sub>
            <sin>
              <const value="0.15634177638391544"/>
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
        <pi/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
