<population size="6">
  <genotype version="1" fitness="176.9619695409451" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <sin>
            <cos>
              <segment/>
            </cos>
          </sin>
          <time/>
        </mul>
        <cos>
          <div>
            <sub>
              <time/>
              <const value="1.3479009582420731"/>
            </sub>
            <cos>
              <sub>
                <const value="1.3768879710041422"/>
                <pi/>
              </sub>
            </cos>
          </div>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <add>
        <mul>
          <add>
            <div>
              <time/>
              <adf/>
            </div>
            <sin>
              <const value="0.02061834086218428"/>
            </sin>
          </add>
          <const value="0.5968089014013251"/>
        </mul>
        <div>
          <sub>
            <mul>
              <const value="0.8151034506784458"/>
              <adf/>
            </mul>
            <mul>
              <const value="0.8151034506784458"/>
              <adf/>
            </mul>
          </sub>
          <sin>
            <segment/>
          </sin>
        </div>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="176.35778094734948" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <sin>
            <cos>
              <segment/>
            </cos>
          </sin>
          <time/>
        </mul>
        <cos>
          <div>
            <sub>
              <time/>
              <const value="1.3768879710041422"/>
            </sub>
            <cos>
              <sub>
                <const value="1.3768879710041422"/>
                <pi/>
              </sub>
            </cos>
          </div>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <add>
        <mul>
          <add>
            <div>
              <time/>
              <adf/>
            </div>
            <sin>
              <const value="0.02061834086218428"/>
            </sin>
          </add>
          <const value="0.5968089014013251"/>
        </mul>
        <div>
          <sub>
            <mul>
              <const value="0.8151034506784458"/>
              <adf/>
            </mul>
            <mul>
              <const value="0.8151034506784458"/>
              <adf/>
            </mul>
          </sub>
          <sin>
            <segment/>
          </sin>
        </div>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="174.70385437321957" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <sin>
            <cos>
              <segment/>
            </cos>
          </sin>
          <time/>
        </mul>
        <cos>
          <div>
            <time/>
            <cos>
              <sub>
                <const value="1.3768879710041422"/>
                <pi/>
              </sub>
            </cos>
          </div>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <add>
        <mul>
          <add>
            <div>
              <time/>
              <adf/>
            </div>
            <sin>
              <const value="0.02061834086218428"/>
            </sin>
          </add>
          <const value="0.5968089014013251"/>
        </mul>
        <div>
          <sub>
            <mul>
              <const value="0.8151034506784458"/>
              <adf/>
            </mul>
            <mul>
              <const value="0.8151034506784458"/>
              <adf/>
            </mul>
          </sub>
          <sin>
            <segment/>
          </sin>
        </div>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="172.2441888144526" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <sin>
            <cos>
              <segment/>
            </cos>
          </sin>
          <time/>
        </mul>
        <cos>
          <div>
            <sub>
              <time/>
              <add>
                <sin>
                  <pi/>
                </sin>
                <cos>
                  <pi/>
                </cos>
              </add>
            </sub>
            <cos>
              <sub>
                <const value="1.3768879710041422"/>
                <pi/>
              </sub>
            </cos>
          </div>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <add>
        <mul>
          <add>
            <div>
              <time/>
              <adf/>
            </div>
            <sin>
              <const value="0.02061834086218428"/>
            </sin>
          </add>
          <const value="0.5968089014013251"/>
        </mul>
        <div>
          <sub>
            <mul>
              <const value="0.8151034506784458"/>
              <adf/>
            </mul>
            <mul>
              <const value="0.8151034506784458"/>
              <adf/>
            </mul>
          </sub>
          <sin>
            <segment/>
          </sin>
        </div>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="171.99003569629042" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <sin>
            <cos>
              <segment/>
            </cos>
          </sin>
          <time/>
        </mul>
        <cos>
          <div>
            <sub>
              <time/>
              <const value="1.3479009582420731"/>
            </sub>
            <cos>
              <sub>
                <const value="1.3768879710041422"/>
                <pi/>
              </sub>
            </cos>
          </div>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <add>
        <mul>
          <add>
            <mul>
              <add>
                <mul>
                  <add>
                    <div>
                      <time/>
                      <adf/>
                    </div>
                    <sin>
                      <const value="0.02061834086218428"/>
                    </sin>
                  </add>
                  <const value="0.5968089014013251"/>
                </mul>
                <div>
                  <sub>
                    <mul>
                      <const value="0.8151034506784458"/>
                      <adf/>
                    </mul>
                    <mul>
                      <const value="0.8151034506784458"/>
                      <adf/>
                    </mul>
                  </sub>
                  <sin>
                    <cos>
                      <sub>
                        <sin>
                          <const value="0.02061834086218428"/>
                        </sin>
                        <segment/>
                      </sub>
                    </cos>
                  </sin>
                </div>
              </add>
              <const value="0.5968089014013251"/>
            </mul>
            <div>
              <sub>
                <mul>
                  <const value="0.8151034506784458"/>
                  <adf/>
                </mul>
                <mul>
                  <const value="0.8151034506784458"/>
                  <adf/>
                </mul>
              </sub>
              <sin>
                <mul>
                  <sub>
                    <segment/>
                    <adf/>
                  </sub>
                  <adf/>
                </mul>
              </sin>
            </div>
          </add>
          <const value="0.5968089014013251"/>
        </mul>
        <div>
          <sub>
            <mul>
              <const value="0.8151034506784458"/>
              <adf/>
            </mul>
            <mul>
              <const value="0.8151034506784458"/>
              <adf/>
            </mul>
          </sub>
          <sin>
            <mul>
              <sub>
                <segment/>
                <adf/>
              </sub>
              <adf/>
            </mul>
          </sin>
        </div>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="165.52698935809568" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <sin>
            <cos>
              <segment/>
            </cos>
          </sin>
          <time/>
        </mul>
        <cos>
          <div>
            <time/>
            <cos>
              <sub>
                <const value="1.3768879710041422"/>
                <pi/>
              </sub>
            </cos>
          </div>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <add>
        <mul>
          <add>
            <mul>
              <add>
                <mul>
                  <add>
                    <div>
                      <time/>
                      <adf/>
                    </div>
                    <sin>
                      <const value="0.02061834086218428"/>
                    </sin>
                  </add>
                  <const value="0.5968089014013251"/>
                </mul>
                <div>
                  <time/>
                  <adf/>
                </div>
              </add>
              <const value="0.5968089014013251"/>
            </mul>
            <div>
              <sub>
                <mul>
                  <const value="0.8151034506784458"/>
                  <adf/>
                </mul>
                <mul>
                  <const value="0.8151034506784458"/>
                  <adf/>
                </mul>
              </sub>
              <sin>
                <cos>
                  <sub>
                    <sin>
                      <cos>
                        <cos>
                          <sin>
                            <time/>
                          </sin>
                        </cos>
                      </cos>
                    </sin>
                    <segment/>
                  </sub>
                </cos>
              </sin>
            </div>
          </add>
          <const value="0.5968089014013251"/>
        </mul>
        <div>
          <sub>
            <mul>
              <const value="0.8151034506784458"/>
              <adf/>
            </mul>
            <mul>
              <const value="0.8151034506784458"/>
              <adf/>
            </mul>
          </sub>
          <sin>
            <cos>
              <sub>
                <sin>
                  <cos>
                    <cos>
                      <sin>
                        <const value="0.02061834086218428"/>
                      </sin>
                    </cos>
                  </cos>
                </sin>
                <segment/>
              </sub>
            </cos>
          </sin>
        </div>
      </add>
    </vertical>
  </genotype>
</population>
