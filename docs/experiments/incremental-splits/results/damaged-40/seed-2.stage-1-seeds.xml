<population generation="39" size="6">
  <genotype version="1" generation="39" fitness="173.42118833152827" gait="sidewinding" sidewinding_index="0.9456">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <const value="1.8791916927144139"/>
          </mul>
          <sub>
            <pi/>
            <add>
              <const value="1.8174980685724829"/>
              <sub>
                <mul>
                  <time/>
                  <const value="1.8791916927144139"/>
                </mul>
                <sub>
                  <segment/>
                  <div>
                    <segment/>
                    <add>
                      <pi/>
                      <time/>
                    </add>
                  </div>
                </sub>
              </sub>
            </add>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" generation="39" fitness="160.77799539130893" gait="sidewinding" sidewinding_index="0.9313">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <const value="1.768899347376587"/>
          </mul>
          <sub>
            <sub>
              <segment/>
              <sub>
                <mul>
                  <div>
                    <time/>
                    <const value="1.0676202893700495"/>
                  </div>
                  <pi/>
                </mul>
                <const value="1.0852945538925762"/>
              </sub>
            </sub>
            <sin>
              <div>
                <pi/>
                <const value="0.8327109488159687"/>
              </div>
            </sin>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" generation="39" fitness="159.80587809093925" gait="sidewinding" sidewinding_index="0.9812">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <const value="1.8791916927144139"/>
          </mul>
          <sub>
            <const value="1.5365461223528665"/>
            <sub>
              <mul>
                <time/>
                <const value="1.8791916927144139"/>
              </mul>
              <sub>
                <segment/>
                <time/>
              </sub>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <adf/>
          <pi/>
        </sub>
        <div>
          <sin>
            <adf/>
          </sin>
          <segment/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" generation="39" fitness="159.0695140560142" gait="sidewinding" sidewinding_index="0.9694">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <const value="1.768899347376587"/>
          </mul>
          <sub>
            <sub>
              <segment/>
              <sub>
                <mul>
                  <time/>
                  <pi/>
                </mul>
                <const value="1.0852945538925762"/>
              </sub>
            </sub>
            <sin>
              <div>
                <segment/>
                <add>
                  <cos>
                    <const value="1.8791916927144139"/>
                  </cos>
                  <segment/>
                </add>
              </div>
            </sin>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" generation="39" fitness="157.35576068965446" gait="sidewinding" sidewinding_index="0.9386">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <time/>
              <const value="1.0676202893700495"/>
            </div>
            <pi/>
          </mul>
          <sub>
            <segment/>
            <sub>
              <mul>
                <time/>
                <const value="1.8791916927144139"/>
              </mul>
              <add>
                <sin>
                  <pi/>
                </sin>
                <const value="0.20527271689529014"/>
              </add>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" generation="39" fitness="154.39142379473233" gait="sidewinding" sidewinding_index="0.9241">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <const value="1.768899347376587"/>
          </mul>
          <sub>
            <sub>
              <segment/>
              <sub>
                <mul>
                  <div>
                    <time/>
                    <const value="1.0676202893700495"/>
                  </div>
                  <pi/>
                </mul>
                <const value="1.0852945538925762"/>
              </sub>
            </sub>
            <sin>
              <div>
                <const value="0.20527271689529014"/>
                <const value="0.8327109488159687"/>
              </div>
            </sin>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
