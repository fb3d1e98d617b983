<population size="6">
  <genotype version="1" fitness="288.2036944531363" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <div>
                <const value="1.8442966865299217"/>
                <segment/>
              </div>
              <add>
                <div>
                  <time/>
                  <const value="1.0699945537315345"/>
                </div>
                <add>
                  <time/>
                  <add>
                    <div>
                      <div>
                        <const value="0.3421299893856342"/>
                        <segment/>
                      </div>
                      <const value="0.9727736366136797"/>
                    </div>
                    <add>
                      <time/>
                      <add>
                        <time/>
                        <segment/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <adf/>
          <const value="1.8268496868103974"/>
        </sub>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="283.9225569127415" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <div>
                <const value="1.8442966865299217"/>
                <segment/>
              </div>
              <add>
                <div>
                  <time/>
                  <const value="1.052033079853398"/>
                </div>
                <add>
                  <time/>
                  <add>
                    <div>
                      <div>
                        <const value="0.3421299893856342"/>
                        <segment/>
                      </div>
                      <const value="0.9727736366136797"/>
                    </div>
                    <add>
                      <time/>
                      <add>
                        <time/>
                        <segment/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <adf/>
          <const value="1.860019171730871"/>
        </sub>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="282.8576736393813" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <div>
              <const value="1.8442966865299217"/>
              <segment/>
            </div>
            <add>
              <div>
                <time/>
                <const value="0.9727736366136797"/>
              </div>
              <add>
                <div>
                  <pi/>
                  <const value="1.1382076733741384"/>
                </div>
                <add>
                  <div>
                    <time/>
                    <const value="1.8442966865299217"/>
                  </div>
                  <add>
                    <time/>
                    <add>
                      <div>
                        <div>
                          <div>
                            <time/>
                            <const value="0.9727736366136797"/>
                          </div>
                          <div>
                            <pi/>
                            <const value="1.1382076733741384"/>
                          </div>
                        </div>
                        <const value="1.0699945537315345"/>
                      </div>
                      <add>
                        <time/>
                        <add>
                          <div>
                            <div>
                              <const value="0.3421299893856342"/>
                              <segment/>
                            </div>
                            <const value="0.9727736366136797"/>
                          </div>
                          <add>
                            <time/>
                            <segment/>
                          </add>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <adf/>
          <const value="1.8268496868103974"/>
        </sub>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="280.1868713346164" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <div>
            <time/>
            <const value="0.9727736366136797"/>
          </div>
          <add>
            <time/>
            <add>
              <div>
                <const value="1.8442966865299217"/>
                <segment/>
              </div>
              <add>
                <div>
                  <time/>
                  <const value="1.0699945537315345"/>
                </div>
                <add>
                  <time/>
                  <add>
                    <div>
                      <div>
                        <const value="0.3421299893856342"/>
                        <segment/>
                      </div>
                      <const value="0.9727736366136797"/>
                    </div>
                    <add>
                      <time/>
                      <add>
                        <time/>
                        <segment/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <adf/>
          <const value="1.8268496868103974"/>
        </sub>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="280.1047725079736" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <div>
            <time/>
            <const value="0.9727736366136797"/>
          </div>
          <add>
            <time/>
            <add>
              <div>
                <const value="1.8442966865299217"/>
                <segment/>
              </div>
              <add>
                <div>
                  <time/>
                  <sin>
                    <const value="1.052033079853398"/>
                  </sin>
                </div>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <segment/>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <adf/>
          <const value="1.8268496868103974"/>
        </sub>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="277.7071610255177" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <div>
                <const value="1.8442966865299217"/>
                <segment/>
              </div>
              <add>
                <time/>
                <add>
                  <div>
                    <div>
                      <div>
                        <time/>
                        <sin>
                          <const value="1.052033079853398"/>
                        </sin>
                      </div>
                      <div>
                        <div>
                          <div>
                            <time/>
                            <const value="1.0699945537315345"/>
                          </div>
                          <div>
                            <time/>
                            <const value="1.0699945537315345"/>
                          </div>
                        </div>
                        <const value="1.0699945537315345"/>
                      </div>
                    </div>
                    <const value="1.0699945537315345"/>
                  </div>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <segment/>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <adf/>
          <const value="1.860019171730871"/>
        </sub>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
