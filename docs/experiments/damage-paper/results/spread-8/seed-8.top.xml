<population size="6">
  <genotype version="1" fitness="74.47221146490632" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <const value="0.43301671376057826"/>
                <time/>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <time/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="71.57054254884076" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.43301671376057826"/>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <mul>
              <adf/>
              <segment/>
            </mul>
          </cos>
          <sub>
            <cos>
              <const value="0.6199731037606657"/>
            </cos>
            <div>
              <const value="0.1257353056269197"/>
              <time/>
            </div>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="70.72663280953309" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.43301671376057826"/>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <pi/>
          </cos>
          <sub>
            <cos>
              <const value="0.6199731037606657"/>
            </cos>
            <div>
              <const value="0.1257353056269197"/>
              <time/>
            </div>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="70.58652296633214" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.43301671376057826"/>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <div>
                <add>
                  <const value="0.040963520728220626"/>
                  <segment/>
                </add>
                <adf/>
              </div>
              <cos>
                <const value="1.3209380037964829"/>
              </cos>
            </sub>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <sub>
                <const value="0.16620624971465414"/>
                <adf/>
              </sub>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="69.41641566348666" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <const value="0.43301671376057826"/>
              <time/>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <mul>
              <adf/>
              <segment/>
            </mul>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="52.41715949202098" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <const value="0.9477216009181264"/>
            <time/>
          </sub>
          <sub>
            <div>
              <time/>
              <cos>
                <const value="1.4661089754538856"/>
              </cos>
            </div>
            <segment/>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <add>
              <div>
                <mul>
                  <sub>
                    <const value="1.447360879033328"/>
                    <cos>
                      <const value="1.3597510235346972"/>
                    </cos>
                  </sub>
                  <add>
                    <cos>
                      <const value="0.7233481744687569"/>
                    </cos>
                    <const value="1.5278999954844616"/>
                  </add>
                </mul>
                <segment/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </add>
          </cos>
          <sub>
            <adf/>
            <time/>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
