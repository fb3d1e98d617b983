<population size="6">
  <genotype version="1" fitness="62.176015032437505" gait="rolling">
    <horizontal>
      <mul>
        <const value="0.8762428946401439"/>
        <cos>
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
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.28810500418953455" range="1.7568679592468595" threshold="0.14715857432107704"/>
  </genotype>
  <genotype version="1" fitness="62.176015032437505" gait="rolling">
    <horizontal>
      <mul>
        <const value="0.8762428946401439"/>
        <cos>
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
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.28810500418953455" range="1.7568679592468595" threshold="0.44444021082625307"/>
  </genotype>
  <genotype version="1" fitness="62.176015032437505" gait="rolling">
    <horizontal>
      <mul>
        <const value="0.8762428946401439"/>
        <cos>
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
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="1.1462385462318374" range="1.7568679592468595" threshold="0.44444021082625307"/>
  </genotype>
  <genotype version="1" fitness="62.176015032437505" gait="rolling">
    <horizontal>
      <mul>
        <const value="0.8762428946401439"/>
        <cos>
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
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="1.1462385462318374" range="1.7568679592468595" threshold="0.34098966247809803"/>
  </genotype>
  <genotype version="1" fitness="62.176015032437505" gait="rolling">
    <horizontal>
      <mul>
        <const value="0.8762428946401439"/>
        <cos>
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
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="1.1462385462318374" range="1.7047919798807152" threshold="0.4477562951954627"/>
  </genotype>
  <genotype version="1" fitness="62.176015032437505" gait="rolling">
    <horizontal>
      <mul>
        <const value="0.8762428946401439"/>
        <cos>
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
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.8546864453013545" range="0.906199947301896" threshold="0.14715857432107704"/>
  </genotype>
</population>
