<population size="6">
  <genotype version="1" fitness="253.15226573256209" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.7306323622997986"/>
            </div>
            <sub>
              <time/>
              <const value="1.8972155153142285"/>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="248.13701501619607" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <sub>
                <add>
                  <mul>
                    <const value="1.9581104448851177"/>
                    <time/>
                  </mul>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                </add>
                <time/>
              </sub>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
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
                          <const value="1.9581104448851177"/>
                          <time/>
                        </mul>
                        <mul>
                          <time/>
                          <pi/>
                        </mul>
                      </add>
                      <time/>
                    </sub>
                    <div>
                      <segment/>
                      <const value="1.3598353223280446"/>
                    </div>
                  </add>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                </sub>
              </cos>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <adf/>
          <const value="0.5865597836000342"/>
        </mul>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="248.11915474363275" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <sub>
                <add>
                  <mul>
                    <const value="1.9581104448851177"/>
                    <time/>
                  </mul>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                </add>
                <time/>
              </sub>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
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
                  <time/>
                  <const value="0.2862766494843343"/>
                </sub>
              </cos>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <mul>
            <adf/>
            <const value="0.5865597836000342"/>
          </mul>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="244.39455178610433" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <sub>
                <add>
                  <mul>
                    <const value="1.9581104448851177"/>
                    <time/>
                  </mul>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                </add>
                <time/>
              </sub>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <cos>
              <sub>
                <sub>
                  <add>
                    <mul>
                      <const value="1.682813784291777"/>
                      <time/>
                    </mul>
                    <mul>
                      <time/>
                      <pi/>
                    </mul>
                  </add>
                  <time/>
                </sub>
                <div>
                  <time/>
                  <cos>
                    <const value="1.3532737594188071"/>
                  </cos>
                </div>
              </sub>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <mul>
            <adf/>
            <const value="0.5865597836000342"/>
          </mul>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="243.9756094275672" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <sub>
                <add>
                  <mul>
                    <const value="1.9581104448851177"/>
                    <time/>
                  </mul>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                </add>
                <time/>
              </sub>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <cos>
              <sub>
                <sub>
                  <sub>
                    <div>
                      <segment/>
                      <const value="1.4708436153728903"/>
                    </div>
                    <segment/>
                  </sub>
                  <sin>
                    <add>
                      <sub>
                        <add>
                          <sub>
                            <add>
                              <mul>
                                <const value="1.9581104448851177"/>
                                <time/>
                              </mul>
                              <mul>
                                <const value="1.9581104448851177"/>
                                <time/>
                              </mul>
                            </add>
                            <time/>
                          </sub>
                          <div>
                            <cos>
                              <sub>
                                <sub>
                                  <add>
                                    <mul>
                                      <const value="1.849865408945061"/>
                                      <pi/>
                                    </mul>
                                    <mul>
                                      <time/>
                                      <pi/>
                                    </mul>
                                  </add>
                                  <time/>
                                </sub>
                                <div>
                                  <time/>
                                  <cos>
                                    <const value="1.3532737594188071"/>
                                  </cos>
                                </div>
                              </sub>
                            </cos>
                            <pi/>
                          </div>
                        </add>
                        <mul>
                          <const value="1.9581104448851177"/>
                          <time/>
                        </mul>
                      </sub>
                      <div>
                        <cos>
                          <sub>
                            <sub>
                              <div>
                                <segment/>
                                <const value="1.7306323622997986"/>
                              </div>
                              <segment/>
                            </sub>
                            <cos>
                              <time/>
                            </cos>
                          </sub>
                        </cos>
                        <pi/>
                      </div>
                    </add>
                  </sin>
                </sub>
                <div>
                  <time/>
                  <cos>
                    <const value="1.0913356688191762"/>
                  </cos>
                </div>
              </sub>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <adf/>
          <const value="0.7727211075953195"/>
        </mul>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="243.46401828674695" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <sub>
                <add>
                  <mul>
                    <const value="1.9581104448851177"/>
                    <time/>
                  </mul>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                </add>
                <time/>
              </sub>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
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
                          <const value="1.9581104448851177"/>
                          <time/>
                        </mul>
                        <mul>
                          <time/>
                          <pi/>
                        </mul>
                      </add>
                      <time/>
                    </sub>
                    <div>
                      <segment/>
                      <const value="1.3598353223280446"/>
                    </div>
                  </add>
                  <mul>
                    <const value="1.9581104448851177"/>
                    <time/>
                  </mul>
                </sub>
              </cos>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <adf/>
          <const value="0.5865597836000342"/>
        </mul>
      </sin>
    </vertical>
  </genotype>
</population>
