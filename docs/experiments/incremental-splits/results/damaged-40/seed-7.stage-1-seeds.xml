<population generation="39" size="6">
  <genotype version="1" generation="39" fitness="158.76258535557767" gait="sidewinding" sidewinding_index="0.9172">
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
            <const value="1.9731065625718316"/>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" generation="39" fitness="144.07846125963607" gait="sidewinding" sidewinding_index="0.947">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <sub>
              <sin>
                <pi/>
              </sin>
              <time/>
            </sub>
          </cos>
          <add>
            <const value="1.8759183204020633"/>
            <segment/>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.8241288355333576"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" generation="39" fitness="142.19994411363632" gait="rolling" sidewinding_index="0.9185">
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
  <genotype version="1" generation="39" fitness="135.23135627368927" gait="rolling" sidewinding_index="0.9561">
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
          <sin>
            <div>
              <adf/>
              <const value="1.8241288355333576"/>
            </div>
          </sin>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" generation="39" fitness="133.68948084939254" gait="rolling" sidewinding_index="0.9158">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <time/>
          </cos>
          <add>
            <const value="1.8759183204020633"/>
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
            <const value="1.8746285588800322"/>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" generation="39" fitness="132.32379158340163" gait="sidewinding" sidewinding_index="0.9642">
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
            <add>
              <const value="1.073278422980145"/>
              <pi/>
            </add>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
</population>
