<population size="6">
  <genotype version="1" fitness="146.2463736992785" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <const value="0.8222670566925059"/>
                    <add>
                      <time/>
                      <add>
                        <segment/>
                        <div>
                          <const value="0.24786702761399715"/>
                          <segment/>
                        </div>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
          <mul>
            <pi/>
            <const value="1.0579584628062602"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <add>
              <cos>
                <div>
                  <const value="1.853679036191442"/>
                  <div>
                    <cos>
                      <const value="0.540835036901921"/>
                    </cos>
                    <sin>
                      <segment/>
                    </sin>
                  </div>
                </div>
              </cos>
              <add>
                <add>
                  <cos>
                    <div>
                      <const value="1.853679036191442"/>
                      <div>
                        <cos>
                          <const value="0.540835036901921"/>
                        </cos>
                        <sub>
                          <time/>
                          <adf/>
                        </sub>
                      </div>
                    </div>
                  </cos>
                  <add>
                    <add>
                      <pi/>
                      <add>
                        <cos>
                          <const value="0.6243693716398335"/>
                        </cos>
                        <add>
                          <adf/>
                          <mul>
                            <cos>
                              <const value="0.6199731037606657"/>
                            </cos>
                            <pi/>
                          </mul>
                        </add>
                      </add>
                    </add>
                    <mul>
                      <cos>
                        <const value="0.6243693716398335"/>
                      </cos>
                      <pi/>
                    </mul>
                  </add>
                </add>
                <mul>
                  <pi/>
                  <const value="1.8399068597408592"/>
                </mul>
              </add>
            </add>
            <mul>
              <cos>
                <const value="0.6199731037606657"/>
              </cos>
              <pi/>
            </mul>
          </add>
          <mul>
            <cos>
              <const value="0.7585738385353671"/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="145.41251694415294" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <const value="0.8222670566925059"/>
                    <add>
                      <time/>
                      <add>
                        <segment/>
                        <div>
                          <const value="0.24786702761399715"/>
                          <segment/>
                        </div>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
          <mul>
            <pi/>
            <const value="1.0579584628062602"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <add>
              <cos>
                <mul>
                  <adf/>
                  <pi/>
                </mul>
              </cos>
              <add>
                <add>
                  <cos>
                    <cos>
                      <const value="0.6243693716398335"/>
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <const value="0.6243693716398335"/>
                    </cos>
                    <add>
                      <adf/>
                      <mul>
                        <cos>
                          <const value="0.6199731037606657"/>
                        </cos>
                        <pi/>
                      </mul>
                    </add>
                  </add>
                </add>
                <mul>
                  <cos>
                    <const value="0.6199731037606657"/>
                  </cos>
                  <pi/>
                </mul>
              </add>
            </add>
            <mul>
              <cos>
                <cos>
                  <cos>
                    <time/>
                  </cos>
                </cos>
              </cos>
              <pi/>
            </mul>
          </add>
          <mul>
            <cos>
              <sub>
                <cos>
                  <cos>
                    <cos>
                      <cos>
                        <time/>
                      </cos>
                    </cos>
                  </cos>
                </cos>
                <div>
                  <const value="1.4159596372639005"/>
                  <const value="1.9712122144631017"/>
                </div>
              </sub>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="144.83383892406928" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <const value="0.8222670566925059"/>
                    <add>
                      <time/>
                      <add>
                        <segment/>
                        <div>
                          <const value="0.24786702761399715"/>
                          <segment/>
                        </div>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
          <mul>
            <pi/>
            <const value="1.0579584628062602"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <add>
              <cos>
                <adf/>
              </cos>
              <add>
                <add>
                  <cos>
                    <cos>
                      <pi/>
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <const value="0.6243693716398335"/>
                    </cos>
                    <add>
                      <adf/>
                      <mul>
                        <cos>
                          <const value="0.6199731037606657"/>
                        </cos>
                        <pi/>
                      </mul>
                    </add>
                  </add>
                </add>
                <mul>
                  <pi/>
                  <const value="1.8399068597408592"/>
                </mul>
              </add>
            </add>
            <mul>
              <cos>
                <const value="0.6243693716398335"/>
              </cos>
              <pi/>
            </mul>
          </add>
          <mul>
            <cos>
              <const value="0.6199731037606657"/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="144.59593932577954" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <const value="0.8222670566925059"/>
                    <add>
                      <time/>
                      <add>
                        <segment/>
                        <div>
                          <const value="0.24786702761399715"/>
                          <segment/>
                        </div>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
          <mul>
            <pi/>
            <const value="1.0579584628062602"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <add>
              <add>
                <cos>
                  <cos>
                    <pi/>
                  </cos>
                </cos>
                <add>
                  <cos>
                    <const value="0.6243693716398335"/>
                  </cos>
                  <add>
                    <adf/>
                    <mul>
                      <cos>
                        <const value="0.6199731037606657"/>
                      </cos>
                      <pi/>
                    </mul>
                  </add>
                </add>
              </add>
              <mul>
                <pi/>
                <const value="1.8399068597408592"/>
              </mul>
            </add>
            <mul>
              <cos>
                <const value="0.6199731037606657"/>
              </cos>
              <pi/>
            </mul>
          </add>
          <mul>
            <cos>
              <const value="0.6243693716398335"/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="144.33452943376815" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <const value="0.8222670566925059"/>
                    <add>
                      <time/>
                      <add>
                        <segment/>
                        <div>
                          <const value="0.24786702761399715"/>
                          <segment/>
                        </div>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
          <mul>
            <pi/>
            <const value="1.0579584628062602"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <const value="1.45607776322534"/>
            <mul>
              <cos>
                <const value="0.6199731037606657"/>
              </cos>
              <pi/>
            </mul>
          </add>
          <mul>
            <cos>
              <cos>
                <add>
                  <mul>
                    <cos>
                      <const value="0.6199731037606657"/>
                    </cos>
                    <pi/>
                  </mul>
                  <add>
                    <add>
                      <add>
                        <const value="1.6841481924533455"/>
                        <sub>
                          <const value="1.447360879033328"/>
                          <cos>
                            <cos>
                              <pi/>
                            </cos>
                          </cos>
                        </sub>
                      </add>
                      <mul>
                        <cos>
                          <const value="0.6199731037606657"/>
                        </cos>
                        <pi/>
                      </mul>
                    </add>
                    <mul>
                      <cos>
                        <const value="0.6199731037606657"/>
                      </cos>
                      <pi/>
                    </mul>
                  </add>
                </add>
              </cos>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="141.6061114378017" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <const value="0.8222670566925059"/>
                    <add>
                      <time/>
                      <add>
                        <segment/>
                        <div>
                          <const value="0.24786702761399715"/>
                          <segment/>
                        </div>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
          <mul>
            <pi/>
            <const value="1.0579584628062602"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <add>
              <cos>
                <const value="1.4159596372639005"/>
              </cos>
              <add>
                <add>
                  <cos>
                    <cos>
                      <const value="0.6243693716398335"/>
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <const value="0.6243693716398335"/>
                    </cos>
                    <add>
                      <adf/>
                      <mul>
                        <cos>
                          <const value="0.6243693716398335"/>
                        </cos>
                        <pi/>
                      </mul>
                    </add>
                  </add>
                </add>
                <mul>
                  <pi/>
                  <const value="1.8399068597408592"/>
                </mul>
              </add>
            </add>
            <mul>
              <cos>
                <cos>
                  <cos>
                    <time/>
                  </cos>
                </cos>
              </cos>
              <pi/>
            </mul>
          </add>
          <mul>
            <cos>
              <sub>
                <cos>
                  <cos>
                    <cos>
                      <segment/>
                    </cos>
                  </cos>
                </cos>
                <div>
                  <const value="1.4159596372639005"/>
                  <const value="1.9712122144631017"/>
                </div>
              </sub>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
</population>
