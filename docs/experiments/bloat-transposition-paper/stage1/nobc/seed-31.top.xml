<population size="6">
  <genotype version="1" fitness="108.22388599192777" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sub>
              <sub>
                <const value="0.9700209336615173"/>
                <time/>
              </sub>
              <sub>
                <add>
                  <const value="1.5462280597539866"/>
                  <time/>
                </add>
                <pi/>
              </sub>
            </sub>
            <sub>
              <segment/>
              <pi/>
            </sub>
          </sub>
          <cos>
            <sub>
              <pi/>
              <pi/>
            </sub>
          </cos>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <sin>
            <div>
              <pi/>
              <time/>
            </div>
          </sin>
          <mul>
            <adf/>
            <mul>
              <const value="1.0200242892480278"/>
              <segment/>
            </mul>
          </mul>
        </sub>
        <adf/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="91.44641455920987" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <sub>
                  <const value="0.9700209336615173"/>
                  <time/>
                </sub>
                <sub>
                  <segment/>
                  <pi/>
                </sub>
              </sub>
              <cos>
                <sub>
                  <pi/>
                  <pi/>
                </sub>
              </cos>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <mul>
            <pi/>
            <segment/>
          </mul>
          <cos>
            <adf/>
          </cos>
        </sub>
        <div>
          <segment/>
          <adf/>
        </div>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="82.3421542069851" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sub>
              <sub>
                <const value="0.9700209336615173"/>
                <time/>
              </sub>
              <sub>
                <add>
                  <const value="1.5462280597539866"/>
                  <time/>
                </add>
                <pi/>
              </sub>
            </sub>
            <sub>
              <cos>
                <time/>
              </cos>
              <div>
                <segment/>
                <const value="0.3092869854033806"/>
              </div>
            </sub>
          </sub>
          <cos>
            <mul>
              <const value="1.4996938619265334"/>
              <const value="1.9439121953533145"/>
            </mul>
          </cos>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <sin>
            <div>
              <pi/>
              <time/>
            </div>
          </sin>
          <mul>
            <adf/>
            <mul>
              <const value="1.0200242892480278"/>
              <segment/>
            </mul>
          </mul>
        </sub>
        <adf/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="79.03245291995925" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sub>
              <sub>
                <const value="0.9700209336615173"/>
                <time/>
              </sub>
              <sub>
                <add>
                  <const value="1.5462280597539866"/>
                  <time/>
                </add>
                <pi/>
              </sub>
            </sub>
            <sub>
              <cos>
                <time/>
              </cos>
              <div>
                <segment/>
                <const value="0.3092869854033806"/>
              </div>
            </sub>
          </sub>
          <cos>
            <mul>
              <const value="1.4996938619265334"/>
              <const value="1.9439121953533145"/>
            </mul>
          </cos>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <sin>
            <div>
              <pi/>
              <time/>
            </div>
          </sin>
          <mul>
            <cos>
              <const value="0.7440787424406308"/>
            </cos>
            <mul>
              <pi/>
              <adf/>
            </mul>
          </mul>
        </sub>
        <adf/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="76.32781866475541" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sub>
              <sub>
                <const value="0.9700209336615173"/>
                <time/>
              </sub>
              <sub>
                <add>
                  <const value="1.5462280597539866"/>
                  <time/>
                </add>
                <pi/>
              </sub>
            </sub>
            <sub>
              <cos>
                <time/>
              </cos>
              <div>
                <segment/>
                <const value="0.3092869854033806"/>
              </div>
            </sub>
          </sub>
          <cos>
            <mul>
              <const value="1.4996938619265334"/>
              <const value="1.9439121953533145"/>
            </mul>
          </cos>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <sub>
            <sin>
              <mul>
                <segment/>
                <const value="0.9926891499561739"/>
              </mul>
            </sin>
            <mul>
              <adf/>
              <mul>
                <const value="1.0200242892480278"/>
                <segment/>
              </mul>
            </mul>
          </sub>
          <adf/>
        </sub>
        <adf/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="71.78607002143866" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sub>
              <sub>
                <const value="0.9700209336615173"/>
                <time/>
              </sub>
              <sub>
                <add>
                  <const value="1.5462280597539866"/>
                  <time/>
                </add>
                <pi/>
              </sub>
            </sub>
            <sub>
              <cos>
                <time/>
              </cos>
              <div>
                <segment/>
                <const value="0.3092869854033806"/>
              </div>
            </sub>
          </sub>
          <cos>
            <mul>
              <const value="1.4996938619265334"/>
              <const value="1.9439121953533145"/>
            </mul>
          </cos>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <sin>
            <div>
              <pi/>
              <time/>
            </div>
          </sin>
          <mul>
            <adf/>
            <mul>
              <const value="1.8511543736866622"/>
              <segment/>
            </mul>
          </mul>
        </sub>
        <adf/>
      </sub>
    </vertical>
  </genotype>
</population>
