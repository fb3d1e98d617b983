<population size="6">
  <genotype version="1" fitness="260.0062116781257" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <const value="0.76393447333633"/>
          <add>
            <div>
              <const value="0.8520423424009718"/>
              <add>
                <div>
                  <div>
                    <cos>
                      <sin>
                        <div>
                          <segment/>
                          <segment/>
                        </div>
                      </sin>
                    </cos>
                    <pi/>
                  </div>
                  <const value="1.4592952088892694"/>
                </div>
                <add>
                  <const value="1.419444609740252"/>
                  <segment/>
                </add>
              </add>
            </div>
            <add>
              <div>
                <const value="0.8520423424009718"/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <const value="1.9903883527866943"/>
                    </add>
                  </add>
                </add>
              </div>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <add>
                        <div>
                          <time/>
                          <const value="0.5352836186500951"/>
                        </div>
                        <segment/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.8273470942750414"/>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="259.9951391483048" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <const value="0.76393447333633"/>
          <add>
            <div>
              <const value="0.8520423424009718"/>
              <add>
                <div>
                  <div>
                    <cos>
                      <sin>
                        <div>
                          <segment/>
                          <segment/>
                        </div>
                      </sin>
                    </cos>
                    <pi/>
                  </div>
                  <const value="1.4592952088892694"/>
                </div>
                <add>
                  <const value="1.419444609740252"/>
                  <segment/>
                </add>
              </add>
            </div>
            <add>
              <div>
                <const value="0.8520423424009718"/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <const value="1.9903883527866943"/>
                    </add>
                  </add>
                </add>
              </div>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <add>
                        <div>
                          <time/>
                          <const value="0.5352836186500951"/>
                        </div>
                        <segment/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="257.30446886263485" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <const value="0.76393447333633"/>
          <add>
            <div>
              <const value="0.8520423424009718"/>
              <add>
                <div>
                  <div>
                    <cos>
                      <sin>
                        <pi/>
                      </sin>
                    </cos>
                    <pi/>
                  </div>
                  <const value="1.4592952088892694"/>
                </div>
                <add>
                  <const value="1.419444609740252"/>
                  <segment/>
                </add>
              </add>
            </div>
            <add>
              <div>
                <const value="0.8520423424009718"/>
                <add>
                  <segment/>
                  <time/>
                </add>
              </div>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <add>
                        <div>
                          <time/>
                          <const value="0.5352836186500951"/>
                        </div>
                        <segment/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.1861721670357293"/>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="256.84406997435224" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <const value="0.76393447333633"/>
          <add>
            <div>
              <const value="0.8520423424009718"/>
              <add>
                <div>
                  <div>
                    <cos>
                      <sin>
                        <div>
                          <segment/>
                          <segment/>
                        </div>
                      </sin>
                    </cos>
                    <pi/>
                  </div>
                  <const value="1.4592952088892694"/>
                </div>
                <add>
                  <const value="1.419444609740252"/>
                  <segment/>
                </add>
              </add>
            </div>
            <add>
              <div>
                <const value="0.8520423424009718"/>
                <add>
                  <div>
                    <time/>
                    <const value="0.5352836186500951"/>
                  </div>
                  <segment/>
                </add>
              </div>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <add>
                        <div>
                          <time/>
                          <const value="0.5352836186500951"/>
                        </div>
                        <segment/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.8273470942750414"/>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="256.0821964305383" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <const value="0.76393447333633"/>
          <add>
            <div>
              <const value="0.8520423424009718"/>
              <add>
                <div>
                  <div>
                    <cos>
                      <sin>
                        <div>
                          <segment/>
                          <segment/>
                        </div>
                      </sin>
                    </cos>
                    <pi/>
                  </div>
                  <const value="1.4592952088892694"/>
                </div>
                <add>
                  <time/>
                  <add>
                    <const value="1.419444609740252"/>
                    <segment/>
                  </add>
                </add>
              </add>
            </div>
            <add>
              <div>
                <const value="0.8520423424009718"/>
                <div>
                  <time/>
                  <const value="0.8207096777718033"/>
                </div>
              </div>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <add>
                        <div>
                          <time/>
                          <const value="0.5352836186500951"/>
                        </div>
                        <segment/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.1861721670357293"/>
        <mul>
          <sin>
            <adf/>
          </sin>
          <const value="1.997746398682491"/>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="253.79040977833316" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <const value="0.76393447333633"/>
          <add>
            <div>
              <const value="0.8520423424009718"/>
              <add>
                <div>
                  <div>
                    <div>
                      <cos>
                        <sin>
                          <div>
                            <segment/>
                            <segment/>
                          </div>
                        </sin>
                      </cos>
                      <pi/>
                    </div>
                    <const value="1.4592952088892694"/>
                  </div>
                  <const value="1.4592952088892694"/>
                </div>
                <add>
                  <const value="1.419444609740252"/>
                  <segment/>
                </add>
              </add>
            </div>
            <add>
              <div>
                <const value="0.8520423424009718"/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <const value="1.9903883527866943"/>
                    </add>
                  </add>
                </add>
              </div>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <add>
                        <div>
                          <time/>
                          <const value="0.5352836186500951"/>
                        </div>
                        <segment/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.1861721670357293"/>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </mul>
    </vertical>
  </genotype>
</population>
