<population size="6">
  <genotype version="1" fitness="206.13908697801105" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sub>
              <sub>
                <sub>
                  <time/>
                  <cos>
                    <pi/>
                  </cos>
                </sub>
                <add>
                  <mul>
                    <sub>
                      <const value="0.6086050753125811"/>
                      <const value="1.6370972752554476"/>
                    </sub>
                    <segment/>
                  </mul>
                  <add>
                    <cos>
                      <sin>
                        <pi/>
                      </sin>
                    </cos>
                    <const value="1.5470099482536226"/>
                  </add>
                </add>
              </sub>
              <div>
                <mul>
                  <pi/>
                  <mul>
                    <pi/>
                    <mul>
                      <const value="1.517632940861002"/>
                      <sin>
                        <const value="0.5412440272455608"/>
                      </sin>
                    </mul>
                  </mul>
                </mul>
                <pi/>
              </div>
            </sub>
            <add>
              <mul>
                <sub>
                  <const value="0.6086050753125811"/>
                  <cos>
                    <pi/>
                  </cos>
                </sub>
                <segment/>
              </mul>
              <add>
                <cos>
                  <sin>
                    <sub>
                      <mul>
                        <mul>
                          <time/>
                          <const value="0.0707006584397456"/>
                        </mul>
                        <segment/>
                      </mul>
                      <add>
                        <mul>
                          <sub>
                            <const value="0.6086050753125811"/>
                            <const value="1.6370972752554476"/>
                          </sub>
                          <segment/>
                        </mul>
                        <add>
                          <cos>
                            <sin>
                              <pi/>
                            </sin>
                          </cos>
                          <const value="1.5470099482536226"/>
                        </add>
                      </add>
                    </sub>
                  </sin>
                </cos>
                <const value="1.5470099482536226"/>
              </add>
            </add>
          </sub>
          <div>
            <sub>
              <div>
                <time/>
                <const value="0.11285530692676415"/>
              </div>
              <add>
                <div>
                  <time/>
                  <const value="0.11285530692676415"/>
                </div>
                <time/>
              </add>
            </sub>
            <const value="0.2631431173538896"/>
          </div>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <time/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="196.80262884195292" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sub>
              <sub>
                <mul>
                  <sub>
                    <const value="0.2037777100337228"/>
                    <pi/>
                  </sub>
                  <const value="1.03650460268976"/>
                </mul>
                <cos>
                  <sin>
                    <mul>
                      <sub>
                        <const value="0.6086050753125811"/>
                        <const value="1.6370972752554476"/>
                      </sub>
                      <segment/>
                    </mul>
                  </sin>
                </cos>
              </sub>
              <sub>
                <const value="0.5846360633737218"/>
                <sub>
                  <const value="1.1523234326627874"/>
                  <segment/>
                </sub>
              </sub>
            </sub>
            <add>
              <mul>
                <sub>
                  <const value="0.6086050753125811"/>
                  <const value="1.6370972752554476"/>
                </sub>
                <segment/>
              </mul>
              <add>
                <cos>
                  <sin>
                    <pi/>
                  </sin>
                </cos>
                <const value="1.5470099482536226"/>
              </add>
            </add>
          </sub>
          <add>
            <div>
              <time/>
              <const value="0.11285530692676415"/>
            </div>
            <time/>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <time/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="193.3773899311684" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sub>
              <sub>
                <sub>
                  <time/>
                  <cos>
                    <pi/>
                  </cos>
                </sub>
                <add>
                  <mul>
                    <sub>
                      <const value="0.6086050753125811"/>
                      <const value="1.6370972752554476"/>
                    </sub>
                    <segment/>
                  </mul>
                  <add>
                    <cos>
                      <sin>
                        <pi/>
                      </sin>
                    </cos>
                    <const value="1.5470099482536226"/>
                  </add>
                </add>
              </sub>
              <div>
                <mul>
                  <pi/>
                  <mul>
                    <pi/>
                    <mul>
                      <const value="1.517632940861002"/>
                      <sin>
                        <const value="0.5412440272455608"/>
                      </sin>
                    </mul>
                  </mul>
                </mul>
                <cos>
                  <const value="0.9786143191516377"/>
                </cos>
              </div>
            </sub>
            <add>
              <mul>
                <sub>
                  <const value="0.6086050753125811"/>
                  <cos>
                    <pi/>
                  </cos>
                </sub>
                <segment/>
              </mul>
              <add>
                <cos>
                  <sin>
                    <sub>
                      <mul>
                        <mul>
                          <time/>
                          <const value="1.6370972752554476"/>
                        </mul>
                        <segment/>
                      </mul>
                      <add>
                        <mul>
                          <cos>
                            <pi/>
                          </cos>
                          <sin>
                            <const value="0.6086050753125811"/>
                          </sin>
                        </mul>
                        <add>
                          <cos>
                            <sin>
                              <pi/>
                            </sin>
                          </cos>
                          <const value="1.5470099482536226"/>
                        </add>
                      </add>
                    </sub>
                  </sin>
                </cos>
                <const value="1.5470099482536226"/>
              </add>
            </add>
          </sub>
          <div>
            <sub>
              <div>
                <time/>
                <const value="0.11285530692676415"/>
              </div>
              <add>
                <pi/>
                <time/>
              </add>
            </sub>
            <const value="0.2631431173538896"/>
          </div>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <time/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="189.71650116568765" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sub>
              <sub>
                <sub>
                  <time/>
                  <cos>
                    <pi/>
                  </cos>
                </sub>
                <add>
                  <mul>
                    <sub>
                      <const value="0.6086050753125811"/>
                      <const value="1.6370972752554476"/>
                    </sub>
                    <segment/>
                  </mul>
                  <add>
                    <cos>
                      <sin>
                        <pi/>
                      </sin>
                    </cos>
                    <const value="1.5470099482536226"/>
                  </add>
                </add>
              </sub>
              <div>
                <mul>
                  <time/>
                  <const value="0.0707006584397456"/>
                </mul>
                <pi/>
              </div>
            </sub>
            <add>
              <mul>
                <sub>
                  <const value="0.6086050753125811"/>
                  <cos>
                    <pi/>
                  </cos>
                </sub>
                <segment/>
              </mul>
              <add>
                <cos>
                  <sin>
                    <sub>
                      <mul>
                        <mul>
                          <time/>
                          <const value="1.6370972752554476"/>
                        </mul>
                        <segment/>
                      </mul>
                      <add>
                        <mul>
                          <sub>
                            <const value="0.6086050753125811"/>
                            <const value="1.6370972752554476"/>
                          </sub>
                          <segment/>
                        </mul>
                        <const value="1.2965245324881467"/>
                      </add>
                    </sub>
                  </sin>
                </cos>
                <const value="1.5470099482536226"/>
              </add>
            </add>
          </sub>
          <div>
            <sub>
              <div>
                <time/>
                <const value="0.11285530692676415"/>
              </div>
              <add>
                <pi/>
                <time/>
              </add>
            </sub>
            <const value="0.2631431173538896"/>
          </div>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <time/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="180.8966099666592" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sub>
              <sub>
                <sub>
                  <time/>
                  <cos>
                    <pi/>
                  </cos>
                </sub>
                <add>
                  <mul>
                    <sub>
                      <const value="0.6086050753125811"/>
                      <const value="1.6370972752554476"/>
                    </sub>
                    <segment/>
                  </mul>
                  <add>
                    <cos>
                      <sin>
                        <pi/>
                      </sin>
                    </cos>
                    <const value="1.5470099482536226"/>
                  </add>
                </add>
              </sub>
              <div>
                <mul>
                  <pi/>
                  <mul>
                    <pi/>
                    <mul>
                      <const value="1.517632940861002"/>
                      <sin>
                        <const value="0.5412440272455608"/>
                      </sin>
                    </mul>
                  </mul>
                </mul>
                <pi/>
              </div>
            </sub>
            <add>
              <mul>
                <sub>
                  <const value="0.6086050753125811"/>
                  <cos>
                    <pi/>
                  </cos>
                </sub>
                <segment/>
              </mul>
              <add>
                <cos>
                  <sin>
                    <sub>
                      <mul>
                        <mul>
                          <time/>
                          <const value="1.6370972752554476"/>
                        </mul>
                        <segment/>
                      </mul>
                      <add>
                        <mul>
                          <sub>
                            <const value="0.6086050753125811"/>
                            <const value="1.6370972752554476"/>
                          </sub>
                          <segment/>
                        </mul>
                        <add>
                          <cos>
                            <sin>
                              <pi/>
                            </sin>
                          </cos>
                          <const value="1.5470099482536226"/>
                        </add>
                      </add>
                    </sub>
                  </sin>
                </cos>
                <const value="1.5470099482536226"/>
              </add>
            </add>
          </sub>
          <div>
            <sub>
              <div>
                <time/>
                <const value="0.11285530692676415"/>
              </div>
              <add>
                <pi/>
                <time/>
              </add>
            </sub>
            <const value="0.2631431173538896"/>
          </div>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <time/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="170.0611795778036" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sub>
              <time/>
              <cos>
                <sin>
                  <mul>
                    <cos>
                      <sin>
                        <const value="1.7371171448068574"/>
                      </sin>
                    </cos>
                    <cos>
                      <add>
                        <mul>
                          <sub>
                            <const value="0.6086050753125811"/>
                            <const value="1.6370972752554476"/>
                          </sub>
                          <segment/>
                        </mul>
                        <add>
                          <cos>
                            <sin>
                              <pi/>
                            </sin>
                          </cos>
                          <const value="1.5470099482536226"/>
                        </add>
                      </add>
                    </cos>
                  </mul>
                </sin>
              </cos>
            </sub>
            <add>
              <mul>
                <sub>
                  <const value="0.6086050753125811"/>
                  <const value="1.6370972752554476"/>
                </sub>
                <segment/>
              </mul>
              <add>
                <cos>
                  <const value="0.36470278467179407"/>
                </cos>
                <const value="1.5470099482536226"/>
              </add>
            </add>
          </sub>
          <div>
            <sub>
              <div>
                <time/>
                <const value="0.11285530692676415"/>
              </div>
              <add>
                <div>
                  <time/>
                  <const value="0.11285530692676415"/>
                </div>
                <time/>
              </add>
            </sub>
            <const value="0.2631431173538896"/>
          </div>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <const value="1.8316678036045606"/>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
