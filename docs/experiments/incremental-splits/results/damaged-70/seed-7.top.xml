<population size="6">
  <genotype version="1" fitness="106.08327647350933">
    <horizontal>
      <cos>
        <mul>
          <mul>
            <add>
              <const value="0.7074741930313262"/>
              <pi/>
            </add>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
          <sub>
            <const value="0.15173522412548057"/>
            <pi/>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <div>
            <adf/>
            <const value="1.8746285588800322"/>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="97.3411325368022">
    <horizontal>
      <cos>
        <mul>
          <mul>
            <add>
              <const value="0.7074741930313262"/>
              <pi/>
            </add>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
          <sub>
            <const value="0.15173522412548057"/>
            <pi/>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <div>
            <adf/>
            <const value="1.9695874040799188"/>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="91.04967296238368">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <time/>
          </add>
          <pi/>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.9695874040799188"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="88.51527874678247">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <time/>
          </add>
          <pi/>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.8746285588800322"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="87.69155650094073">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <time/>
          </add>
          <sub>
            <const value="0.15173522412548057"/>
            <pi/>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <const value="1.8746285588800322"/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="85.32154807815941">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <time/>
          </add>
          <pi/>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <div>
            <adf/>
            <const value="1.8746285588800322"/>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
</population>
