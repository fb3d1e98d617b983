<population size="6">
  <genotype version="1" fitness="219.23894762750683" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sub>
                <add>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                  <mul>
                    <const value="0.5852426829227912"/>
                    <pi/>
                  </mul>
                </add>
                <mul>
                  <const value="0.7427194345546417"/>
                  <segment/>
                </mul>
              </sub>
              <div>
                <cos>
                  <cos>
                    <sub>
                      <add>
                        <sub>
                          <add>
                            <mul>
                              <pi/>
                              <time/>
                            </mul>
                            <mul>
                              <const value="0.5852426829227912"/>
                              <pi/>
                            </mul>
                          </add>
                          <mul>
                            <const value="0.7427194345546417"/>
                            <segment/>
                          </mul>
                        </sub>
                        <mul>
                          <const value="0.18391783954589358"/>
                          <segment/>
                        </mul>
                      </add>
                      <sub>
                        <cos>
                          <sin>
                            <div>
                              <sub>
                                <add>
                                  <mul>
                                    <pi/>
                                    <time/>
                                  </mul>
                                  <mul>
                                    <const value="0.5852426829227912"/>
                                    <pi/>
                                  </mul>
                                </add>
                                <mul>
                                  <const value="0.7427194345546417"/>
                                  <segment/>
                                </mul>
                              </sub>
                              <mul>
                                <const value="1.6955872207994749"/>
                                <const value="1.2053111757333446"/>
                              </mul>
                            </div>
                          </sin>
                        </cos>
                        <time/>
                      </sub>
                    </sub>
                  </cos>
                </cos>
                <mul>
                  <segment/>
                  <segment/>
                </mul>
              </div>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="217.32337962072506" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sub>
                <add>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                  <mul>
                    <const value="0.5852426829227912"/>
                    <pi/>
                  </mul>
                </add>
                <mul>
                  <const value="0.7427194345546417"/>
                  <segment/>
                </mul>
              </sub>
              <div>
                <cos>
                  <cos>
                    <sub>
                      <add>
                        <sub>
                          <add>
                            <mul>
                              <pi/>
                              <time/>
                            </mul>
                            <mul>
                              <const value="0.5852426829227912"/>
                              <pi/>
                            </mul>
                          </add>
                          <mul>
                            <const value="0.7427194345546417"/>
                            <segment/>
                          </mul>
                        </sub>
                        <div>
                          <cos>
                            <div>
                              <add>
                                <sub>
                                  <cos>
                                    <add>
                                      <segment/>
                                      <time/>
                                    </add>
                                  </cos>
                                  <const value="0.4331040061628495"/>
                                </sub>
                                <mul>
                                  <const value="0.9505622849507798"/>
                                  <pi/>
                                </mul>
                              </add>
                              <cos>
                                <sin>
                                  <div>
                                    <sub>
                                      <const value="0.2567046255681704"/>
                                      <segment/>
                                    </sub>
                                    <mul>
                                      <const value="1.6955872207994749"/>
                                      <const value="1.2053111757333446"/>
                                    </mul>
                                  </div>
                                </sin>
                              </cos>
                            </div>
                          </cos>
                          <pi/>
                        </div>
                      </add>
                      <sub>
                        <cos>
                          <sin>
                            <div>
                              <sub>
                                <mul>
                                  <const value="0.5852426829227912"/>
                                  <pi/>
                                </mul>
                                <sub>
                                  <div>
                                    <segment/>
                                    <const value="1.4708436153728903"/>
                                  </div>
                                  <sub>
                                    <pi/>
                                    <mul>
                                      <const value="0.7427194345546417"/>
                                      <segment/>
                                    </mul>
                                  </sub>
                                </sub>
                              </sub>
                              <mul>
                                <add>
                                  <cos>
                                    <pi/>
                                  </cos>
                                  <mul>
                                    <segment/>
                                    <pi/>
                                  </mul>
                                </add>
                                <const value="1.2053111757333446"/>
                              </mul>
                            </div>
                          </sin>
                        </cos>
                        <time/>
                      </sub>
                    </sub>
                  </cos>
                </cos>
                <mul>
                  <segment/>
                  <segment/>
                </mul>
              </div>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="217.00234862761056" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sub>
                <add>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                  <mul>
                    <const value="0.5852426829227912"/>
                    <pi/>
                  </mul>
                </add>
                <mul>
                  <const value="0.7427194345546417"/>
                  <segment/>
                </mul>
              </sub>
              <div>
                <cos>
                  <cos>
                    <sub>
                      <add>
                        <sub>
                          <add>
                            <mul>
                              <pi/>
                              <time/>
                            </mul>
                            <mul>
                              <const value="0.5852426829227912"/>
                              <pi/>
                            </mul>
                          </add>
                          <mul>
                            <const value="0.7427194345546417"/>
                            <segment/>
                          </mul>
                        </sub>
                        <div>
                          <cos>
                            <div>
                              <add>
                                <sub>
                                  <cos>
                                    <add>
                                      <segment/>
                                      <time/>
                                    </add>
                                  </cos>
                                  <const value="0.4331040061628495"/>
                                </sub>
                                <mul>
                                  <const value="0.9505622849507798"/>
                                  <pi/>
                                </mul>
                              </add>
                              <cos>
                                <sin>
                                  <div>
                                    <sub>
                                      <const value="0.2567046255681704"/>
                                      <segment/>
                                    </sub>
                                    <mul>
                                      <const value="1.6955872207994749"/>
                                      <const value="1.2053111757333446"/>
                                    </mul>
                                  </div>
                                </sin>
                              </cos>
                            </div>
                          </cos>
                          <pi/>
                        </div>
                      </add>
                      <sub>
                        <cos>
                          <sin>
                            <div>
                              <sub>
                                <mul>
                                  <sub>
                                    <pi/>
                                    <const value="1.8972155153142285"/>
                                  </sub>
                                  <segment/>
                                </mul>
                                <sub>
                                  <div>
                                    <segment/>
                                    <const value="1.4708436153728903"/>
                                  </div>
                                  <sub>
                                    <time/>
                                    <const value="1.8972155153142285"/>
                                  </sub>
                                </sub>
                              </sub>
                              <mul>
                                <const value="1.6955872207994749"/>
                                <const value="1.2053111757333446"/>
                              </mul>
                            </div>
                          </sin>
                        </cos>
                        <time/>
                      </sub>
                    </sub>
                  </cos>
                </cos>
                <mul>
                  <segment/>
                  <segment/>
                </mul>
              </div>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="216.84401421928843" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sub>
                <add>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                  <mul>
                    <const value="0.5852426829227912"/>
                    <div>
                      <pi/>
                      <pi/>
                    </div>
                  </mul>
                </add>
                <mul>
                  <const value="0.7427194345546417"/>
                  <segment/>
                </mul>
              </sub>
              <div>
                <cos>
                  <cos>
                    <sub>
                      <add>
                        <pi/>
                        <const value="1.6964553544309322"/>
                      </add>
                      <sub>
                        <add>
                          <time/>
                          <add>
                            <time/>
                            <add>
                              <sub>
                                <add>
                                  <mul>
                                    <pi/>
                                    <time/>
                                  </mul>
                                  <mul>
                                    <const value="1.6829178524684838"/>
                                    <pi/>
                                  </mul>
                                </add>
                                <mul>
                                  <const value="0.7427194345546417"/>
                                  <segment/>
                                </mul>
                              </sub>
                              <div>
                                <cos>
                                  <segment/>
                                </cos>
                                <segment/>
                              </div>
                            </add>
                          </add>
                        </add>
                        <mul>
                          <const value="0.7427194345546417"/>
                          <segment/>
                        </mul>
                      </sub>
                    </sub>
                  </cos>
                </cos>
                <segment/>
              </div>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="216.5584947976367" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sub>
                <add>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                  <mul>
                    <const value="0.5852426829227912"/>
                    <pi/>
                  </mul>
                </add>
                <mul>
                  <const value="0.5852426829227912"/>
                  <segment/>
                </mul>
              </sub>
              <div>
                <cos>
                  <cos>
                    <sub>
                      <add>
                        <sub>
                          <add>
                            <mul>
                              <pi/>
                              <time/>
                            </mul>
                            <mul>
                              <mul>
                                <div>
                                  <time/>
                                  <pi/>
                                </div>
                                <sub>
                                  <segment/>
                                  <segment/>
                                </sub>
                              </mul>
                              <pi/>
                            </mul>
                          </add>
                          <mul>
                            <const value="0.7427194345546417"/>
                            <segment/>
                          </mul>
                        </sub>
                        <div>
                          <cos>
                            <cos>
                              <cos>
                                <sub>
                                  <add>
                                    <pi/>
                                    <mul>
                                      <const value="0.7427194345546417"/>
                                      <segment/>
                                    </mul>
                                  </add>
                                  <sub>
                                    <const value="0.2567046255681704"/>
                                    <cos>
                                      <time/>
                                    </cos>
                                  </sub>
                                </sub>
                              </cos>
                            </cos>
                          </cos>
                          <pi/>
                        </div>
                      </add>
                      <sub>
                        <cos>
                          <sin>
                            <div>
                              <sub>
                                <mul>
                                  <sub>
                                    <pi/>
                                    <const value="1.8972155153142285"/>
                                  </sub>
                                  <segment/>
                                </mul>
                                <sub>
                                  <div>
                                    <segment/>
                                    <const value="1.4708436153728903"/>
                                  </div>
                                  <sub>
                                    <time/>
                                    <const value="1.8972155153142285"/>
                                  </sub>
                                </sub>
                              </sub>
                              <mul>
                                <const value="1.6955872207994749"/>
                                <const value="1.2053111757333446"/>
                              </mul>
                            </div>
                          </sin>
                        </cos>
                        <time/>
                      </sub>
                    </sub>
                  </cos>
                </cos>
                <mul>
                  <segment/>
                  <segment/>
                </mul>
              </div>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sin>
          <cos>
            <adf/>
          </cos>
        </sin>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="216.44447667084145" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sub>
                <add>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                  <mul>
                    <const value="0.5852426829227912"/>
                    <div>
                      <pi/>
                      <pi/>
                    </div>
                  </mul>
                </add>
                <mul>
                  <const value="0.7427194345546417"/>
                  <segment/>
                </mul>
              </sub>
              <div>
                <cos>
                  <cos>
                    <sub>
                      <add>
                        <pi/>
                        <const value="1.6964553544309322"/>
                      </add>
                      <sub>
                        <add>
                          <time/>
                          <add>
                            <time/>
                            <add>
                              <div>
                                <div>
                                  <pi/>
                                  <pi/>
                                </div>
                                <mul>
                                  <segment/>
                                  <pi/>
                                </mul>
                              </div>
                              <div>
                                <cos>
                                  <segment/>
                                </cos>
                                <segment/>
                              </div>
                            </add>
                          </add>
                        </add>
                        <mul>
                          <const value="0.7427194345546417"/>
                          <segment/>
                        </mul>
                      </sub>
                    </sub>
                  </cos>
                </cos>
                <segment/>
              </div>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
</population>
