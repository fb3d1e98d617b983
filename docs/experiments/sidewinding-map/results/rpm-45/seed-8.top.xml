<population size="6">
  <genotype version="1" fitness="268.93223681568605" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <add>
            <sub>
              <const value="0.3928118299164287"/>
              <time/>
            </sub>
            <sub>
              <add>
                <sub>
                  <const value="1.6829178524684838"/>
                  <time/>
                </sub>
                <sub>
                  <add>
                    <sub>
                      <const value="1.6829178524684838"/>
                      <time/>
                    </sub>
                    <sub>
                      <add>
                        <sub>
                          <const value="0.3928118299164287"/>
                          <time/>
                        </sub>
                        <sub>
                          <segment/>
                          <time/>
                        </sub>
                      </add>
                      <add>
                        <segment/>
                        <segment/>
                      </add>
                    </sub>
                  </add>
                  <add>
                    <segment/>
                    <segment/>
                  </add>
                </sub>
              </add>
              <mul>
                <const value="1.3532737594188071"/>
                <const value="0.5909686020937677"/>
              </mul>
            </sub>
          </add>
          <mul>
            <const value="1.3532737594188071"/>
            <const value="0.5909686020937677"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <div>
            <segment/>
            <segment/>
          </div>
        </cos>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="268.3080472844561" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <add>
            <sub>
              <const value="1.6829178524684838"/>
              <time/>
            </sub>
            <sub>
              <add>
                <sub>
                  <const value="1.6829178524684838"/>
                  <time/>
                </sub>
                <sub>
                  <add>
                    <sub>
                      <const value="0.4035287440868127"/>
                      <time/>
                    </sub>
                    <sub>
                      <segment/>
                      <time/>
                    </sub>
                  </add>
                  <add>
                    <segment/>
                    <segment/>
                  </add>
                </sub>
              </add>
              <add>
                <segment/>
                <segment/>
              </add>
            </sub>
          </add>
          <mul>
            <const value="1.5728348968370949"/>
            <time/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <div>
            <segment/>
            <segment/>
          </div>
        </cos>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="260.8462791593426" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <add>
            <sub>
              <const value="0.3928118299164287"/>
              <time/>
            </sub>
            <sub>
              <add>
                <sub>
                  <const value="1.6829178524684838"/>
                  <time/>
                </sub>
                <sub>
                  <add>
                    <sub>
                      <const value="1.6829178524684838"/>
                      <time/>
                    </sub>
                    <sub>
                      <add>
                        <sub>
                          <const value="0.3928118299164287"/>
                          <time/>
                        </sub>
                        <sub>
                          <segment/>
                          <time/>
                        </sub>
                      </add>
                      <add>
                        <segment/>
                        <segment/>
                      </add>
                    </sub>
                  </add>
                  <add>
                    <segment/>
                    <segment/>
                  </add>
                </sub>
              </add>
              <mul>
                <sin>
                  <const value="0.32554267415234417"/>
                </sin>
                <const value="0.5909686020937677"/>
              </mul>
            </sub>
          </add>
          <mul>
            <const value="1.6829178524684838"/>
            <const value="0.5909686020937677"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <div>
            <segment/>
            <segment/>
          </div>
        </cos>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="260.32558849269725" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <add>
            <sub>
              <const value="0.3928118299164287"/>
              <time/>
            </sub>
            <sub>
              <add>
                <sub>
                  <const value="1.6829178524684838"/>
                  <time/>
                </sub>
                <sub>
                  <add>
                    <sub>
                      <const value="1.6829178524684838"/>
                      <time/>
                    </sub>
                    <sub>
                      <add>
                        <sub>
                          <const value="0.4035287440868127"/>
                          <time/>
                        </sub>
                        <sub>
                          <segment/>
                          <time/>
                        </sub>
                      </add>
                      <add>
                        <segment/>
                        <segment/>
                      </add>
                    </sub>
                  </add>
                  <add>
                    <segment/>
                    <segment/>
                  </add>
                </sub>
              </add>
              <mul>
                <const value="1.3532737594188071"/>
                <const value="0.5909686020937677"/>
              </mul>
            </sub>
          </add>
          <mul>
            <const value="1.6829178524684838"/>
            <const value="0.5909686020937677"/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <div>
            <segment/>
            <segment/>
          </div>
        </cos>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="246.04453622934884" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <sub>
              <const value="1.6829178524684838"/>
              <time/>
            </sub>
            <sub>
              <add>
                <sub>
                  <segment/>
                  <time/>
                </sub>
                <sub>
                  <add>
                    <sub>
                      <const value="1.6829178524684838"/>
                      <time/>
                    </sub>
                    <sub>
                      <add>
                        <sub>
                          <const value="1.6829178524684838"/>
                          <time/>
                        </sub>
                        <sub>
                          <add>
                            <sub>
                              <const value="1.6829178524684838"/>
                              <time/>
                            </sub>
                            <sub>
                              <segment/>
                              <time/>
                            </sub>
                          </add>
                          <add>
                            <segment/>
                            <segment/>
                          </add>
                        </sub>
                      </add>
                      <mul>
                        <const value="1.6829178524684838"/>
                        <time/>
                      </mul>
                    </sub>
                  </add>
                  <mul>
                    <const value="1.3532737594188071"/>
                    <const value="0.5909686020937677"/>
                  </mul>
                </sub>
              </add>
              <add>
                <sub>
                  <const value="1.6829178524684838"/>
                  <time/>
                </sub>
                <sub>
                  <add>
                    <sub>
                      <const value="1.6829178524684838"/>
                      <time/>
                    </sub>
                    <sub>
                      <segment/>
                      <time/>
                    </sub>
                  </add>
                  <mul>
                    <const value="1.3532737594188071"/>
                    <const value="0.5909686020937677"/>
                  </mul>
                </sub>
              </add>
            </sub>
          </add>
          <mul>
            <const value="1.8634969747635268"/>
            <time/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <add>
            <add>
              <const value="1.9060564813351437"/>
              <cos>
                <div>
                  <segment/>
                  <segment/>
                </div>
              </cos>
            </add>
            <add>
              <const value="1.3130014763170517"/>
              <cos>
                <sub>
                  <sin>
                    <sub>
                      <pi/>
                      <add>
                        <time/>
                        <time/>
                      </add>
                    </sub>
                  </sin>
                  <segment/>
                </sub>
              </cos>
            </add>
          </add>
          <sin>
            <sub>
              <add>
                <segment/>
                <time/>
              </add>
              <sub>
                <const value="1.9938343546983643"/>
                <sin>
                  <adf/>
                </sin>
              </sub>
            </sub>
          </sin>
        </sub>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="245.34664154281677" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <sub>
              <const value="1.6829178524684838"/>
              <time/>
            </sub>
            <sub>
              <add>
                <sub>
                  <segment/>
                  <time/>
                </sub>
                <sub>
                  <add>
                    <sub>
                      <const value="0.3928118299164287"/>
                      <time/>
                    </sub>
                    <sub>
                      <add>
                        <sub>
                          <const value="1.6829178524684838"/>
                          <time/>
                        </sub>
                        <sub>
                          <add>
                            <sub>
                              <const value="1.6829178524684838"/>
                              <time/>
                            </sub>
                            <sub>
                              <segment/>
                              <time/>
                            </sub>
                          </add>
                          <add>
                            <segment/>
                            <segment/>
                          </add>
                        </sub>
                      </add>
                      <mul>
                        <const value="1.6829178524684838"/>
                        <time/>
                      </mul>
                    </sub>
                  </add>
                  <mul>
                    <const value="1.3532737594188071"/>
                    <const value="0.5909686020937677"/>
                  </mul>
                </sub>
              </add>
              <add>
                <sub>
                  <const value="1.6829178524684838"/>
                  <time/>
                </sub>
                <sub>
                  <add>
                    <sub>
                      <const value="1.6829178524684838"/>
                      <time/>
                    </sub>
                    <sub>
                      <segment/>
                      <time/>
                    </sub>
                  </add>
                  <mul>
                    <const value="1.3532737594188071"/>
                    <const value="0.5909686020937677"/>
                  </mul>
                </sub>
              </add>
            </sub>
          </add>
          <mul>
            <const value="1.8634969747635268"/>
            <time/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <add>
            <add>
              <const value="1.9060564813351437"/>
              <cos>
                <div>
                  <segment/>
                  <segment/>
                </div>
              </cos>
            </add>
            <add>
              <segment/>
              <time/>
            </add>
          </add>
          <sin>
            <sub>
              <add>
                <add>
                  <const value="1.9060564813351437"/>
                  <cos>
                    <div>
                      <segment/>
                      <segment/>
                    </div>
                  </cos>
                </add>
                <add>
                  <const value="1.3130014763170517"/>
                  <cos>
                    <sub>
                      <sin>
                        <sub>
                          <pi/>
                          <add>
                            <add>
                              <segment/>
                              <time/>
                            </add>
                            <div>
                              <segment/>
                              <segment/>
                            </div>
                          </add>
                        </sub>
                      </sin>
                      <segment/>
                    </sub>
                  </cos>
                </add>
              </add>
              <sin>
                <sub>
                  <add>
                    <segment/>
                    <time/>
                  </add>
                  <sin>
                    <sub>
                      <pi/>
                      <add>
                        <segment/>
                        <time/>
                      </add>
                    </sub>
                  </sin>
                </sub>
              </sin>
            </sub>
          </sin>
        </sub>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
