<population size="6">
  <genotype version="1" fitness="73.47763908436161" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <add>
            <const value="1.630775997277982"/>
            <div>
              <const value="0.0"/>
              <segment/>
            </div>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-0.5128972197906128" range="1.1758839089939084" threshold="0.5181178061492173"/>
  </genotype>
  <genotype version="1" fitness="73.47763908436161" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <add>
            <const value="1.630775997277982"/>
            <div>
              <const value="0.0"/>
              <segment/>
            </div>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="0.9133878002057987" range="1.1881827446526796" threshold="0.22586362113561"/>
  </genotype>
  <genotype version="1" fitness="73.47763908436161" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <add>
            <const value="1.630775997277982"/>
            <div>
              <const value="0.0"/>
              <segment/>
            </div>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="0.9133878002057987" range="1.1881827446526796" threshold="0.5181178061492173"/>
  </genotype>
  <genotype version="1" fitness="73.47763908436161" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <add>
            <const value="1.630775997277982"/>
            <div>
              <const value="0.0"/>
              <segment/>
            </div>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-0.5128972197906128" range="1.21932878453401" threshold="0.27466794006327405"/>
  </genotype>
  <genotype version="1" fitness="73.47763908436161" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <add>
            <const value="1.630775997277982"/>
            <div>
              <const value="0.0"/>
              <segment/>
            </div>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.5316092517004558" range="1.21932878453401" threshold="0.435348576061108"/>
  </genotype>
  <genotype version="1" fitness="73.47763908436161" gait="sidewinding">
    <horizontal>
      <div>
        <sin>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
            <mul>
              <time/>
              <pi/>
            </mul>
          </add>
        </sin>
        <cos>
          <add>
            <const value="1.630775997277982"/>
            <div>
              <const value="0.0"/>
              <segment/>
            </div>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-0.5128972197906128" range="1.1758839089939084" threshold="0.06546226319681138"/>
  </genotype>
</population>
