<genotype version="1" fitness="67.33029951223394" generation="70" gait="rolling" sidewinding_index="0.5696">
  <horizontal>
    <sub>
      <add>
        <div>
          <cos>
            <time/>
          </cos>
          <cos>
            <cos>
              <const value="1.5533438830779396"/>
            </cos>
          </cos>
        </div>
        <add>
          <add>
            <add>
              <time/>
              <pi/>
            </add>
            <sin>
              <time/>
            </sin>
          </add>
          <sub>
            <sub>
              <add>
                <div>
                  <segment/>
                  <pi/>
                </div>
                <div>
                  <segment/>
                  <segment/>
                </div>
              </add>
              <div>
                <add>
                  <time/>
                  <segment/>
                </add>
                <sub>
                  <segment/>
                  <time/>
                </sub>
              </div>
            </sub>
            <add>
              <time/>
              <const value="1.3481510143570175"/>
            </add>
          </sub>
        </add>
      </add>
      <div>
        <add>
          <div>
            <const value="1.0884795416453277"/>
            <pi/>
          </div>
          <div>
            <const value="1.591106631887098"/>
            <pi/>
          </div>
        </add>
        <sub>
          <segment/>
          <time/>
        </sub>
      </div>
    </sub>
  </horizontal>
  <vertical>
    <add>
      <mul>
        <mul>
          <mul>
            <time/>
            <segment/>
          </mul>
          <div>
            <sin>
              <div>
                <adf/>
                <segment/>
              </div>
            </sin>
            <mul>
              <cos>
                <const value="1.9147992933249098"/>
              </cos>
              <div>
                <div>
                  <pi/>
                  <pi/>
                </div>
                <sub>
                  <const value="1.9768109195513364"/>
                  <const value="1.131864667408056"/>
                </sub>
              </div>
            </mul>
          </div>
        </mul>
        <div>
          <sin>
            <mul>
              <sub>
                <segment/>
                <const value="1.3244446291078777"/>
              </sub>
              <mul>
                <mul>
                  <div>
                    <div>
                      <segment/>
                      <time/>
                    </div>
                    <cos>
                      <const value="1.3244446291078777"/>
                    </cos>
                  </div>
                  <sub>
                    <adf/>
                    <adf/>
                  </sub>
                </mul>
                <mul>
                  <sub>
                    <div>
                      <sin>
                        <pi/>
                      </sin>
                      <cos>
                        <sub>
                          <pi/>
                          <time/>
                        </sub>
                      </cos>
                    </div>
                    <cos>
                      <const value="0.44299345924249933"/>
                    </cos>
                  </sub>
                  <div>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                    <sub>
                      <const value="1.2587466474701292"/>
                      <pi/>
                    </sub>
                  </div>
                </mul>
              </mul>
            </mul>
          </sin>
          <mul>
            <mul>
              <div>
                <div>
                  <const value="0.029922760346728472"/>
                  <pi/>
                </div>
                <cos>
                  <const value="0.44299345924249933"/>
                </cos>
              </div>
              <sub>
                <cos>
                  <const value="1.9147992933249098"/>
                </cos>
                <add>
                  <add>
                    <cos>
                      <const value="1.9027307364741899"/>
                    </cos>
                    <cos>
                      <adf/>
                    </cos>
                  </add>
                  <cos>
                    <add>
                      <const value="1.8620000068442786"/>
                      <adf/>
                    </add>
                  </cos>
                </add>
              </sub>
            </mul>
            <mul>
              <sub>
                <add>
                  <const value="1.7791892030997059"/>
                  <time/>
                </add>
                <const value="1.9768109195513364"/>
              </sub>
              <div>
                <time/>
                <adf/>
              </div>
            </mul>
          </mul>
        </div>
      </mul>
      <mul>
        <mul>
          <div>
            <div>
              <segment/>
              <time/>
            </div>
            <cos>
              <const value="0.44299345924249933"/>
            </cos>
          </div>
          <sub>
            <cos>
              <const value="1.9147992933249098"/>
            </cos>
            <add>
              <add>
                <sub>
                  <sin>
                    <adf/>
                  </sin>
                  <sub>
                    <add>
                      <const value="1.7791892030997059"/>
                      <time/>
                    </add>
                    <const value="1.9768109195513364"/>
                  </sub>
                </sub>
                <add>
                  <cos>
                    <const value="1.9147992933249098"/>
                  </cos>
                  <cos>
                    <adf/>
                  </cos>
                </add>
              </add>
              <cos>
                <add>
                  <const value="1.8620000068442786"/>
                  <adf/>
                </add>
              </cos>
            </add>
          </sub>
        </mul>
        <mul>
          <sub>
            <div>
              <const value="0.029922760346728472"/>
              <pi/>
            </div>
            <cos>
              <const value="0.4758701779398289"/>
            </cos>
          </sub>
          <div>
            <time/>
            <adf/>
          </div>
        </mul>
      </mul>
    </add>
  </vertical>
</genotype>
