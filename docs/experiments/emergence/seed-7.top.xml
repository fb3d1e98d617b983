<population size="6">
  <genotype version="1" fitness="219.5676465317999">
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
      <sin>
        <div>
          <adf/>
          <const value="1.3614675182604998"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="219.54964499921365">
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
        <const value="1.6257108375054663"/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="207.92451477133116">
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
      <sin>
        <div>
          <adf/>
          <const value="1.8746285588800322"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="204.83872451471143">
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
  <genotype version="1" fitness="204.74405050768678">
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
      <sin>
        <sin>
          <div>
            <adf/>
            <const value="1.9731065625718316"/>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="204.63981691726772">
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
      <sin>
        <div>
          <adf/>
          <const value="1.9731065625718316"/>
        </div>
      </sin>
    </vertical>
  </genotype>
</population>
