<population size="6">
  <genotype version="1" fitness="205.4668251729449" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <div>
            <segment/>
            <const value="1.3353096873468608"/>
          </div>
          <sub>
            <sin>
              <const value="1.411458231907515"/>
            </sin>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="1.3386456481056845"/>
          </cos>
          <div>
            <add>
              <cos>
                <sub>
                  <add>
                    <segment/>
                    <const value="1.9242148209842986"/>
                  </add>
                  <div>
                    <sin>
                      <segment/>
                    </sin>
                    <const value="0.2555599433125786"/>
                  </div>
                </sub>
              </cos>
              <sub>
                <add>
                  <pi/>
                  <segment/>
                </add>
                <sin>
                  <sub>
                    <add>
                      <segment/>
                      <segment/>
                    </add>
                    <div>
                      <sin>
                        <segment/>
                      </sin>
                      <const value="0.2555599433125786"/>
                    </div>
                  </sub>
                </sin>
              </sub>
            </add>
            <adf/>
          </div>
        </mul>
        <sub>
          <time/>
          <adf/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="201.77500389575175" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <div>
            <segment/>
            <const value="1.3353096873468608"/>
          </div>
          <sub>
            <sin>
              <const value="1.411458231907515"/>
            </sin>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <div>
            <add>
              <cos>
                <sub>
                  <add>
                    <segment/>
                    <segment/>
                  </add>
                  <div>
                    <sin>
                      <segment/>
                    </sin>
                    <const value="0.2555599433125786"/>
                  </div>
                </sub>
              </cos>
              <sub>
                <add>
                  <pi/>
                  <segment/>
                </add>
                <sin>
                  <sub>
                    <cos>
                      <const value="1.3386456481056845"/>
                    </cos>
                    <div>
                      <add>
                        <adf/>
                        <sub>
                          <sub>
                            <adf/>
                            <add>
                              <segment/>
                              <segment/>
                            </add>
                          </sub>
                          <sin>
                            <sub>
                              <div>
                                <pi/>
                                <adf/>
                              </div>
                              <cos>
                                <sub>
                                  <add>
                                    <segment/>
                                    <const value="1.9242148209842986"/>
                                  </add>
                                  <div>
                                    <time/>
                                    <const value="0.1803816918861585"/>
                                  </div>
                                </sub>
                              </cos>
                            </sub>
                          </sin>
                        </sub>
                      </add>
                      <adf/>
                    </div>
                  </sub>
                </sin>
              </sub>
            </add>
            <adf/>
          </div>
        </mul>
        <sub>
          <time/>
          <adf/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="201.68584942826521" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <div>
            <segment/>
            <const value="1.3353096873468608"/>
          </div>
          <sub>
            <sin>
              <const value="1.411458231907515"/>
            </sin>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="1.3386456481056845"/>
          </cos>
          <div>
            <add>
              <cos>
                <sub>
                  <add>
                    <segment/>
                    <const value="1.9242148209842986"/>
                  </add>
                  <div>
                    <sin>
                      <segment/>
                    </sin>
                    <const value="0.2555599433125786"/>
                  </div>
                </sub>
              </cos>
              <sub>
                <add>
                  <pi/>
                  <segment/>
                </add>
                <sin>
                  <sub>
                    <add>
                      <segment/>
                      <segment/>
                    </add>
                    <div>
                      <sin>
                        <segment/>
                      </sin>
                      <const value="0.2555599433125786"/>
                    </div>
                  </sub>
                </sin>
              </sub>
            </add>
            <adf/>
          </div>
        </mul>
        <sub>
          <cos>
            <cos>
              <const value="1.3386456481056845"/>
            </cos>
          </cos>
          <div>
            <add>
              <adf/>
              <const value="1.0013684946431638"/>
            </add>
            <add>
              <add>
                <time/>
                <time/>
              </add>
              <segment/>
            </add>
          </div>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="200.512328174996" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <div>
            <segment/>
            <const value="1.3353096873468608"/>
          </div>
          <sub>
            <sin>
              <const value="1.411458231907515"/>
            </sin>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <div>
            <add>
              <cos>
                <sub>
                  <pi/>
                  <const value="0.259402168827807"/>
                </sub>
              </cos>
              <sub>
                <add>
                  <pi/>
                  <segment/>
                </add>
                <sin>
                  <sub>
                    <cos>
                      <const value="1.3386456481056845"/>
                    </cos>
                    <div>
                      <add>
                        <adf/>
                        <sub>
                          <sub>
                            <adf/>
                            <add>
                              <segment/>
                              <segment/>
                            </add>
                          </sub>
                          <sin>
                            <sub>
                              <div>
                                <pi/>
                                <adf/>
                              </div>
                              <cos>
                                <cos>
                                  <time/>
                                </cos>
                              </cos>
                            </sub>
                          </sin>
                        </sub>
                      </add>
                      <adf/>
                    </div>
                  </sub>
                </sin>
              </sub>
            </add>
            <adf/>
          </div>
        </mul>
        <sub>
          <time/>
          <adf/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="195.7216398984059" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <div>
            <segment/>
            <const value="1.3353096873468608"/>
          </div>
          <sub>
            <div>
              <sin>
                <const value="0.026225655685512272"/>
              </sin>
              <mul>
                <const value="1.673786083845098"/>
                <pi/>
              </mul>
            </div>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <div>
            <add>
              <cos>
                <sub>
                  <add>
                    <segment/>
                    <segment/>
                  </add>
                  <div>
                    <sin>
                      <segment/>
                    </sin>
                    <const value="0.2555599433125786"/>
                  </div>
                </sub>
              </cos>
              <sub>
                <add>
                  <pi/>
                  <segment/>
                </add>
                <sin>
                  <sub>
                    <cos>
                      <segment/>
                    </cos>
                    <div>
                      <sin>
                        <segment/>
                      </sin>
                      <const value="0.2555599433125786"/>
                    </div>
                  </sub>
                </sin>
              </sub>
            </add>
            <adf/>
          </div>
        </mul>
        <sub>
          <time/>
          <adf/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="194.20985614529016" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <div>
            <segment/>
            <const value="1.3353096873468608"/>
          </div>
          <sub>
            <div>
              <sin>
                <const value="0.026225655685512272"/>
              </sin>
              <mul>
                <const value="1.673786083845098"/>
                <pi/>
              </mul>
            </div>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <div>
            <add>
              <cos>
                <sub>
                  <cos>
                    <cos>
                      <const value="1.3386456481056845"/>
                    </cos>
                  </cos>
                  <div>
                    <cos>
                      <const value="1.3209380037964829"/>
                    </cos>
                    <mul>
                      <adf/>
                      <segment/>
                    </mul>
                  </div>
                </sub>
              </cos>
              <sub>
                <add>
                  <pi/>
                  <segment/>
                </add>
                <sin>
                  <sub>
                    <sin>
                      <const value="1.729729788739907"/>
                    </sin>
                    <sin>
                      <pi/>
                    </sin>
                  </sub>
                </sin>
              </sub>
            </add>
            <adf/>
          </div>
        </mul>
        <sub>
          <time/>
          <adf/>
        </sub>
      </mul>
    </vertical>
  </genotype>
</population>
