<population size="6">
  <genotype version="1" fitness="68.53880251725312" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.2357844784280374"/>
          </div>
          <mul>
            <div>
              <time/>
              <pi/>
            </div>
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
    <sensor orientation="-0.2104258728004882" range="1.9767074190996958" threshold="0.020881957819749882"/>
  </genotype>
  <genotype version="1" fitness="68.53880251725312" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.2357844784280374"/>
          </div>
          <mul>
            <div>
              <time/>
              <pi/>
            </div>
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
    <sensor orientation="-0.2104258728004882" range="0.6449526972663552" threshold="0.5104757259401428"/>
  </genotype>
  <genotype version="1" fitness="68.53880251725312" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.2357844784280374"/>
          </div>
          <mul>
            <div>
              <time/>
              <pi/>
            </div>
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
    <sensor orientation="1.4244309288639316" range="0.6449526972663552" threshold="0.5498126066406759"/>
  </genotype>
  <genotype version="1" fitness="68.53880251725312" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.2357844784280374"/>
          </div>
          <mul>
            <div>
              <time/>
              <pi/>
            </div>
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
    <sensor orientation="1.4244309288639316" range="1.1144053479163265" threshold="0.6545945186384677"/>
  </genotype>
  <genotype version="1" fitness="68.53880251725312" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.2357844784280374"/>
          </div>
          <mul>
            <div>
              <time/>
              <pi/>
            </div>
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
    <sensor orientation="-0.6477439112034706" range="1.9767074190996958" threshold="0.23903221400355032"/>
  </genotype>
  <genotype version="1" fitness="68.53880251725312" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.2357844784280374"/>
          </div>
          <mul>
            <div>
              <time/>
              <pi/>
            </div>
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
    <sensor orientation="1.4244309288639316" range="1.4292132705229803" threshold="0.12491173352138994"/>
  </genotype>
</population>
