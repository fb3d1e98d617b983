<population size="6">
  <genotype version="1" fitness="254.15978868073705" gait="tumbling">
    <horizontal>
      <sin>
        <sin>
          <add>
            <div>
              <time/>
              <pi/>
            </div>
            <sub>
              <mul>
                <segment/>
                <const value="0.6390481355695297"/>
              </mul>
              <mul>
                <cos>
                  <pi/>
                </cos>
                <add>
                  <const value="0.176327292150948"/>
                  <add>
                    <const value="0.176327292150948"/>
                    <add>
                      <const value="0.176327292150948"/>
                      <add>
                        <const value="0.176327292150948"/>
                        <add>
                          <const value="0.176327292150948"/>
                          <add>
                            <const value="0.176327292150948"/>
                            <add>
                              <mul>
                                <add>
                                  <sin>
                                    <const value="0.6390481355695297"/>
                                  </sin>
                                  <time/>
                                </add>
                                <pi/>
                              </mul>
                              <time/>
                            </add>
                          </add>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </mul>
            </sub>
          </add>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.979809802049605"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="250.19840257079576" gait="tumbling">
    <horizontal>
      <sin>
        <sin>
          <add>
            <div>
              <time/>
              <pi/>
            </div>
            <sub>
              <mul>
                <segment/>
                <const value="0.6390481355695297"/>
              </mul>
              <mul>
                <cos>
                  <pi/>
                </cos>
                <add>
                  <const value="0.176327292150948"/>
                  <add>
                    <const value="0.176327292150948"/>
                    <add>
                      <const value="0.176327292150948"/>
                      <add>
                        <const value="0.176327292150948"/>
                        <add>
                          <const value="0.176327292150948"/>
                          <add>
                            <const value="0.176327292150948"/>
                            <add>
                              <const value="0.176327292150948"/>
                              <add>
                                <mul>
                                  <add>
                                    <sin>
                                      <const value="0.6390481355695297"/>
                                    </sin>
                                    <time/>
                                  </add>
                                  <pi/>
                                </mul>
                                <time/>
                              </add>
                            </add>
                          </add>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </mul>
            </sub>
          </add>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.6582154929752344"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="250.074536118861" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <div>
            <time/>
            <pi/>
          </div>
          <sub>
            <mul>
              <segment/>
              <const value="0.7988817456822681"/>
            </mul>
            <mul>
              <cos>
                <pi/>
              </cos>
              <add>
                <const value="0.176327292150948"/>
                <add>
                  <const value="0.7988817456822681"/>
                  <add>
                    <mul>
                      <add>
                        <sin>
                          <const value="0.6390481355695297"/>
                        </sin>
                        <time/>
                      </add>
                      <pi/>
                    </mul>
                    <time/>
                  </add>
                </add>
              </add>
            </mul>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.6919821496668082"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="249.98483748815428" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <div>
            <time/>
            <pi/>
          </div>
          <sub>
            <mul>
              <segment/>
              <const value="0.7988817456822681"/>
            </mul>
            <mul>
              <cos>
                <pi/>
              </cos>
              <add>
                <const value="0.176327292150948"/>
                <add>
                  <const value="0.176327292150948"/>
                  <add>
                    <mul>
                      <add>
                        <sin>
                          <const value="0.6390481355695297"/>
                        </sin>
                        <time/>
                      </add>
                      <pi/>
                    </mul>
                    <time/>
                  </add>
                </add>
              </add>
            </mul>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.979809802049605"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="249.80759363967152" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <div>
            <time/>
            <pi/>
          </div>
          <sub>
            <mul>
              <segment/>
              <const value="0.7988817456822681"/>
            </mul>
            <mul>
              <cos>
                <pi/>
              </cos>
              <add>
                <const value="0.176327292150948"/>
                <add>
                  <const value="0.176327292150948"/>
                  <add>
                    <mul>
                      <add>
                        <sin>
                          <const value="0.6390481355695297"/>
                        </sin>
                        <time/>
                      </add>
                      <pi/>
                    </mul>
                    <time/>
                  </add>
                </add>
              </add>
            </mul>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.6582154929752344"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="248.1520808841985" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <div>
            <time/>
            <pi/>
          </div>
          <sub>
            <mul>
              <segment/>
              <const value="0.7988817456822681"/>
            </mul>
            <mul>
              <cos>
                <pi/>
              </cos>
              <add>
                <const value="0.176327292150948"/>
                <add>
                  <const value="0.176327292150948"/>
                  <add>
                    <const value="0.176327292150948"/>
                    <add>
                      <const value="0.176327292150948"/>
                      <add>
                        <const value="0.176327292150948"/>
                        <add>
                          <const value="0.176327292150948"/>
                          <add>
                            <mul>
                              <add>
                                <sin>
                                  <const value="0.6390481355695297"/>
                                </sin>
                                <time/>
                              </add>
                              <pi/>
                            </mul>
                            <time/>
                          </add>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </mul>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.6919821496668082"/>
      </mul>
    </vertical>
  </genotype>
</population>
