<population size="6">
  <genotype version="1" fitness="188.20687395771975" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <mul>
              <segment/>
              <const value="0.19571062172497733"/>
            </mul>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <pi/>
          <adf/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="181.56837867428695" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <mul>
                <pi/>
                <time/>
              </mul>
              <cos>
                <cos>
                  <cos>
                    <const value="0.49522514035475984"/>
                  </cos>
                </cos>
              </cos>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <pi/>
            <const value="1.5015808207696977"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="180.86251019772556" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <mul>
              <segment/>
              <const value="0.17776588308232566"/>
            </mul>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <div>
            <div>
              <const value="1.6398006124424909"/>
              <div>
                <const value="1.2214205029486371"/>
                <add>
                  <div>
                    <segment/>
                    <sub>
                      <time/>
                      <div>
                        <pi/>
                        <adf/>
                      </div>
                    </sub>
                  </div>
                  <const value="0.278457933469217"/>
                </add>
              </div>
            </div>
            <sin>
              <pi/>
            </sin>
          </div>
          <div>
            <pi/>
            <adf/>
          </div>
        </mul>
        <sub>
          <pi/>
          <adf/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="177.97186091765778" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <mul>
                <pi/>
                <time/>
              </mul>
              <sub>
                <time/>
                <time/>
              </sub>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <pi/>
            <const value="1.5015808207696977"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="175.68642058613514" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <mul>
              <segment/>
              <const value="0.19571062172497733"/>
            </mul>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <div>
            <const value="1.6398006124424909"/>
            <div>
              <const value="1.2214205029486371"/>
              <add>
                <div>
                  <add>
                    <cos>
                      <const value="0.5012203620113118"/>
                    </cos>
                    <const value="1.4800170330055655"/>
                  </add>
                  <sub>
                    <add>
                      <segment/>
                      <time/>
                    </add>
                    <div>
                      <pi/>
                      <adf/>
                    </div>
                  </sub>
                </div>
                <const value="0.278457933469217"/>
              </add>
            </div>
          </div>
          <sin>
            <pi/>
          </sin>
        </div>
        <div>
          <pi/>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="175.4993424146957" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <mul>
                <mul>
                  <mul>
                    <const value="0.7581333031764605"/>
                    <const value="0.6753764518127221"/>
                  </mul>
                  <pi/>
                </mul>
                <mul>
                  <time/>
                  <const value="1.7996308579690568"/>
                </mul>
              </mul>
              <mul>
                <const value="0.5852426829227912"/>
                <pi/>
              </mul>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <const value="1.725127167550959"/>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
