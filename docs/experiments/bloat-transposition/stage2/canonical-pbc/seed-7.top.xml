<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <add>
          <add>
            <sin>
              <cos>
                <const value="1.6336708123661072"/>
              </cos>
            </sin>
            <add>
              <segment/>
              <time/>
            </add>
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
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.5542548846527742" range="1.3191425753147503" threshold="0.6860872716437372"/>
  </genotype>
  <genotype version="1" fitness="118.67635840913859">
    <horizontal>
      <cos>
        <add>
          <add>
            <cos>
              <const value="1.18164899096342"/>
            </cos>
            <add>
              <time/>
              <segment/>
            </add>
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
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.5542548846527742" range="1.1788232522308937" threshold="0.041424888787607174"/>
  </genotype>
  <genotype version="1" fitness="118.67635840913859">
    <horizontal>
      <cos>
        <add>
          <add>
            <cos>
              <const value="1.18164899096342"/>
            </cos>
            <add>
              <time/>
              <segment/>
            </add>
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
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.5542548846527742" range="0.6703159413313283" threshold="0.6860872716437372"/>
  </genotype>
  <genotype version="1" fitness="118.67635840913859">
    <horizontal>
      <cos>
        <add>
          <add>
            <cos>
              <const value="1.18164899096342"/>
            </cos>
            <add>
              <segment/>
              <time/>
            </add>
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
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.5542548846527742" range="1.1788232522308937" threshold="0.041424888787607174"/>
  </genotype>
  <genotype version="1" fitness="118.67635840913859">
    <horizontal>
      <cos>
        <add>
          <add>
            <cos>
              <const value="1.18164899096342"/>
            </cos>
            <add>
              <time/>
              <segment/>
            </add>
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
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.5542548846527742" range="0.6879701266764757" threshold="0.6860872716437372"/>
  </genotype>
  <genotype version="1" fitness="118.67635840913859">
    <horizontal>
      <cos>
        <add>
          <add>
            <cos>
              <const value="1.18164899096342"/>
            </cos>
            <add>
              <segment/>
              <time/>
            </add>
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
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.1569483833532903" range="0.6879701266764757" threshold="0.09511355509906645"/>
  </genotype>
</population>
