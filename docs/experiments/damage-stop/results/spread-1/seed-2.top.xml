<population size="6">
  <genotype version="1" fitness="180.69989164758906" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <div>
              <add>
                <segment/>
                <pi/>
              </add>
              <const value="1.115069890856281"/>
            </div>
            <sub>
              <pi/>
              <time/>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <cos>
              <adf/>
            </cos>
          </cos>
          <adf/>
        </mul>
        <sub>
          <add>
            <time/>
            <segment/>
          </add>
          <sin>
            <sub>
              <div>
                <sin>
                  <pi/>
                </sin>
                <mul>
                  <sub>
                    <const value="0.15491018935945622"/>
                    <const value="0.6780507492986201"/>
                  </sub>
                  <div>
                    <add>
                      <const value="0.5132611144190156"/>
                      <const value="0.25537215606162245"/>
                    </add>
                    <segment/>
                  </div>
                </mul>
              </div>
              <segment/>
            </sub>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="178.70522810223693" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <sub>
              <div>
                <add>
                  <segment/>
                  <pi/>
                </add>
                <const value="1.115069890856281"/>
              </div>
              <sub>
                <pi/>
                <time/>
              </sub>
            </sub>
          </add>
          <mul>
            <const value="1.3532737594188071"/>
            <const value="0.28470312052972946"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="1.1640451431084056"/>
          <adf/>
        </mul>
        <sub>
          <add>
            <time/>
            <segment/>
          </add>
          <sin>
            <adf/>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="178.4965699736556" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <sub>
              <div>
                <add>
                  <segment/>
                  <pi/>
                </add>
                <const value="1.115069890856281"/>
              </div>
              <sub>
                <pi/>
                <time/>
              </sub>
            </sub>
          </add>
          <mul>
            <const value="1.3532737594188071"/>
            <const value="0.28470312052972946"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="1.3323921209049023"/>
          <adf/>
        </mul>
        <sub>
          <add>
            <time/>
            <segment/>
          </add>
          <sin>
            <adf/>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="177.5336283750443" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <sub>
              <div>
                <add>
                  <segment/>
                  <pi/>
                </add>
                <const value="1.115069890856281"/>
              </div>
              <sub>
                <pi/>
                <time/>
              </sub>
            </sub>
          </add>
          <mul>
            <const value="1.3532737594188071"/>
            <const value="0.28470312052972946"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="1.1640451431084056"/>
          <adf/>
        </mul>
        <sub>
          <add>
            <time/>
            <div>
              <adf/>
              <adf/>
            </div>
          </add>
          <sin>
            <adf/>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="177.37576832341094" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <div>
              <add>
                <segment/>
                <pi/>
              </add>
              <const value="1.115069890856281"/>
            </div>
            <sub>
              <pi/>
              <time/>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="1.1640451431084056"/>
          <adf/>
        </mul>
        <sub>
          <add>
            <time/>
            <segment/>
          </add>
          <sin>
            <sub>
              <div>
                <sin>
                  <pi/>
                </sin>
                <mul>
                  <sub>
                    <const value="0.15491018935945622"/>
                    <const value="0.6780507492986201"/>
                  </sub>
                  <div>
                    <add>
                      <const value="0.5132611144190156"/>
                      <const value="0.25537215606162245"/>
                    </add>
                    <segment/>
                  </div>
                </mul>
              </div>
              <segment/>
            </sub>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="177.104231721331" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <sub>
              <div>
                <add>
                  <segment/>
                  <pi/>
                </add>
                <const value="1.115069890856281"/>
              </div>
              <sub>
                <pi/>
                <time/>
              </sub>
            </sub>
          </add>
          <mul>
            <const value="1.3532737594188071"/>
            <const value="0.28470312052972946"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="0.7208784097343348"/>
          <adf/>
        </mul>
        <sub>
          <add>
            <time/>
            <segment/>
          </add>
          <sin>
            <mul>
              <cos>
                <const value="1.7242359698152563"/>
              </cos>
              <div>
                <const value="1.9781800739572353"/>
                <adf/>
              </div>
            </mul>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
</population>
