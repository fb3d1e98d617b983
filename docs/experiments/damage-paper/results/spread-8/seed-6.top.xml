<population size="6">
  <genotype version="1" fitness="89.15224444218529" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <const value="1.994979533237354"/>
                <add>
                  <time/>
                  <cos>
                    <div>
                      <const value="1.8046138470157176"/>
                      <segment/>
                    </div>
                  </cos>
                </add>
              </add>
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
              <cos>
                <sub>
                  <time/>
                  <pi/>
                </sub>
              </cos>
              <div>
                <const value="1.4159596372639005"/>
                <const value="1.9712122144631017"/>
              </div>
            </sub>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <cos>
                <sub>
                  <cos>
                    <add>
                      <adf/>
                      <segment/>
                    </add>
                  </cos>
                  <sin>
                    <sin>
                      <segment/>
                    </sin>
                  </sin>
                </sub>
              </cos>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="89.07873219899028" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <const value="1.994979533237354"/>
                <add>
                  <time/>
                  <cos>
                    <div>
                      <const value="1.8046138470157176"/>
                      <segment/>
                    </div>
                  </cos>
                </add>
              </add>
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
              <cos>
                <sub>
                  <time/>
                  <pi/>
                </sub>
              </cos>
              <div>
                <const value="1.4159596372639005"/>
                <const value="1.9712122144631017"/>
              </div>
            </sub>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <const value="0.6199731037606657"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="88.74136083188681" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <const value="1.994979533237354"/>
                <add>
                  <time/>
                  <cos>
                    <div>
                      <const value="1.8046138470157176"/>
                      <segment/>
                    </div>
                  </cos>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <cos>
              <cos>
                <const value="1.3597510235346972"/>
              </cos>
            </cos>
          </cos>
          <sub>
            <div>
              <pi/>
              <cos>
                <const value="0.5012203620113118"/>
              </cos>
            </div>
            <mul>
              <pi/>
              <pi/>
            </mul>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="88.74136083179077" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <const value="1.994979533237354"/>
                <add>
                  <time/>
                  <cos>
                    <div>
                      <const value="1.8046138470157176"/>
                      <segment/>
                    </div>
                  </cos>
                </add>
              </add>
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
              <cos>
                <add>
                  <cos>
                    <pi/>
                  </cos>
                  <pi/>
                </add>
              </cos>
              <div>
                <adf/>
                <cos>
                  <cos>
                    <cos>
                      <const value="0.5012203620113118"/>
                    </cos>
                  </cos>
                </cos>
              </div>
            </sub>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <add>
                <segment/>
                <pi/>
              </add>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="88.74136083179077" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <const value="1.994979533237354"/>
                <add>
                  <time/>
                  <cos>
                    <div>
                      <const value="1.8046138470157176"/>
                      <segment/>
                    </div>
                  </cos>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <const value="1.3597510235346972"/>
          </cos>
          <add>
            <add>
              <cos>
                <const value="0.5012203620113118"/>
              </cos>
              <cos>
                <cos>
                  <sub>
                    <cos>
                      <cos>
                        <cos>
                          <cos>
                            <const value="0.6199731037606657"/>
                          </cos>
                        </cos>
                      </cos>
                    </cos>
                    <div>
                      <add>
                        <cos>
                          <cos>
                            <cos>
                              <time/>
                            </cos>
                          </cos>
                        </cos>
                        <sub>
                          <const value="1.447360879033328"/>
                          <cos>
                            <sub>
                              <cos>
                                <add>
                                  <adf/>
                                  <segment/>
                                </add>
                              </cos>
                              <sin>
                                <sin>
                                  <segment/>
                                </sin>
                              </sin>
                            </sub>
                          </cos>
                        </sub>
                      </add>
                      <adf/>
                    </div>
                  </sub>
                </cos>
              </cos>
            </add>
            <mul>
              <pi/>
              <pi/>
            </mul>
          </add>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="88.74136083179077" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <const value="1.994979533237354"/>
                <add>
                  <time/>
                  <cos>
                    <div>
                      <const value="1.8046138470157176"/>
                      <segment/>
                    </div>
                  </cos>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <const value="1.3597510235346972"/>
          </cos>
          <add>
            <cos>
              <cos>
                <const value="1.3597510235346972"/>
              </cos>
            </cos>
            <sub>
              <const value="1.447360879033328"/>
              <cos>
                <sub>
                  <pi/>
                  <const value="1.940978304281621"/>
                </sub>
              </cos>
            </sub>
          </add>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
