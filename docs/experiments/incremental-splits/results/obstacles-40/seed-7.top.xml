<population size="6">
  <genotype version="1" fitness="150.27284216448388">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <sub>
              <pi/>
              <time/>
            </sub>
          </cos>
          <add>
            <add>
              <const value="0.3153756939178689"/>
              <pi/>
            </add>
            <add>
              <const value="1.8759183204020633"/>
              <segment/>
            </add>
          </add>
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
  <genotype version="1" fitness="143.7788735539128">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <time/>
          </cos>
          <add>
            <add>
              <const value="0.3153756939178689"/>
              <pi/>
            </add>
            <add>
              <const value="1.8759183204020633"/>
              <segment/>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <div>
            <adf/>
            <const value="1.8241288355333576"/>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="142.98666326178392">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <time/>
          </cos>
          <add>
            <add>
              <const value="0.3153756939178689"/>
              <pi/>
            </add>
            <add>
              <const value="1.8759183204020633"/>
              <segment/>
            </add>
          </add>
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
  <genotype version="1" fitness="141.26645314964756">
    <horizontal>
      <sin>
        <mul>
          <cos>
            <time/>
          </cos>
          <add>
            <pi/>
            <add>
              <const value="1.8759183204020633"/>
              <segment/>
            </add>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <const value="1.9731065625718316"/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="140.13200725295772">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <time/>
          </cos>
          <add>
            <const value="1.5786702704123499"/>
            <segment/>
          </add>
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
  <genotype version="1" fitness="129.53441681848236">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <time/>
          </cos>
          <add>
            <add>
              <const value="0.20618832110446927"/>
              <pi/>
            </add>
            <add>
              <const value="1.8759183204020633"/>
              <segment/>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <div>
            <adf/>
            <const value="1.8241288355333576"/>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
</population>
