<population size="6">
  <genotype version="1" fitness="100.79133359256303">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="1.2859184826398777"/>
            </sub>
            <time/>
          </add>
          <mul>
            <time/>
            <const value="1.5268845918158827"/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="99.33438395206747">
    <horizontal>
      <cos>
        <add>
          <add>
            <segment/>
            <time/>
          </add>
          <mul>
            <time/>
            <const value="1.5268845918158827"/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="94.00144789724753">
    <horizontal>
      <cos>
        <add>
          <time/>
          <mul>
            <add>
              <mul>
                <const value="0.4025862476140727"/>
                <add>
                  <pi/>
                  <segment/>
                </add>
              </mul>
              <pi/>
            </add>
            <div>
              <time/>
              <pi/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <adf/>
        </cos>
        <mul>
          <adf/>
          <const value="0.8031700130311263"/>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="90.80944025036257">
    <horizontal>
      <cos>
        <add>
          <time/>
          <mul>
            <add>
              <mul>
                <const value="0.4025862476140727"/>
                <add>
                  <add>
                    <segment/>
                    <time/>
                  </add>
                  <mul>
                    <time/>
                    <const value="1.5268845918158827"/>
                  </mul>
                </add>
              </mul>
              <pi/>
            </add>
            <div>
              <time/>
              <pi/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="87.25030892449315">
    <horizontal>
      <cos>
        <div>
          <sin>
            <sin>
              <time/>
            </sin>
          </sin>
          <div>
            <sub>
              <segment/>
              <const value="1.4044686907554151"/>
            </sub>
            <mul>
              <segment/>
              <segment/>
            </mul>
          </div>
        </div>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="69.22188251454637">
    <horizontal>
      <cos>
        <add>
          <time/>
          <mul>
            <add>
              <add>
                <div>
                  <pi/>
                  <segment/>
                </div>
                <time/>
              </add>
              <add>
                <segment/>
                <time/>
              </add>
            </add>
            <div>
              <time/>
              <pi/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <const value="0.17545236052492785"/>
          <const value="0.8705979338001084"/>
        </add>
        <mul>
          <add>
            <time/>
            <const value="0.7613315098851476"/>
          </add>
          <sin>
            <adf/>
          </sin>
        </mul>
      </sub>
    </vertical>
  </genotype>
</population>
