<population size="6">
  <genotype version="1" fitness="74.40699131909008" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.3395410855853527"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <add>
          <lrf/>
          <adf/>
        </add>
      </sin>
    </vertical>
    <sensor orientation="0.40575171415620526" range="1.5563549785291257" threshold="0.4668692729410458"/>
  </genotype>
  <genotype version="1" fitness="70.24985084671758" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.3395410855853527"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <add>
          <lrf/>
          <adf/>
        </add>
      </sin>
    </vertical>
    <sensor orientation="0.23465153808468453" range="0.7169419508047798" threshold="0.2515911826331814"/>
  </genotype>
  <genotype version="1" fitness="66.12386482315141" gait="undulation">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.3395410855853527"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <add>
          <lrf/>
          <adf/>
        </add>
      </sin>
    </vertical>
    <sensor orientation="0.4428002388471741" range="0.9184138764313525" threshold="0.17893411929694678"/>
  </genotype>
  <genotype version="1" fitness="66.10499422081894" gait="undulation">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.3395410855853527"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <add>
          <lrf/>
          <adf/>
        </add>
      </sin>
    </vertical>
    <sensor orientation="-1.219883894449498" range="0.7169419508047798" threshold="0.005118087275058248"/>
  </genotype>
  <genotype version="1" fitness="57.41279305247101" gait="undulation">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.3395410855853527"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="1.2766448466870957" range="1.4457143012158624" threshold="0.06990715936178002"/>
  </genotype>
  <genotype version="1" fitness="57.41279305247101" gait="undulation">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.3395410855853527"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="0.3196736795884685" range="1.0813416828037328" threshold="0.1636994912673692"/>
  </genotype>
</population>
