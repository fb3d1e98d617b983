<population size="6">
  <genotype version="1" fitness="200.22821755297446" gait="tumbling">
    <horizontal>
      <sub>
        <div>
          <add>
            <add>
              <sub>
                <div>
                  <time/>
                  <pi/>
                </div>
                <sub>
                  <time/>
                  <const value="1.8972155153142285"/>
                </sub>
              </sub>
              <sub>
                <const value="0.3382930349140394"/>
                <const value="0.33911884175433005"/>
              </sub>
            </add>
            <mul>
              <div>
                <pi/>
                <const value="0.43007535306530875"/>
              </div>
              <add>
                <add>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                  <sub>
                    <time/>
                    <const value="1.8972155153142285"/>
                  </sub>
                </add>
                <mul>
                  <pi/>
                  <const value="0.563630554751513"/>
                </mul>
              </add>
            </mul>
          </add>
          <cos>
            <sub>
              <div>
                <segment/>
                <const value="1.7306323622997986"/>
              </div>
              <add>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
                <sub>
                  <time/>
                  <const value="1.8972155153142285"/>
                </sub>
              </add>
            </sub>
          </cos>
        </div>
        <cos>
          <cos>
            <const value="1.3532737594188071"/>
          </cos>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <const value="0.5865597836000342"/>
        <adf/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="200.19814491041998" gait="sidewinding">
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
                        <pi/>
                        <mul>
                          <segment/>
                          <const value="0.2448843193589496"/>
                        </mul>
                      </add>
                      <sub>
                        <cos>
                          <sin>
                            <div>
                              <add>
                                <sub>
                                  <sub>
                                    <div>
                                      <segment/>
                                      <const value="1.7306323622997986"/>
                                    </div>
                                    <segment/>
                                  </sub>
                                  <sin>
                                    <pi/>
                                  </sin>
                                </sub>
                                <div>
                                  <time/>
                                  <pi/>
                                </div>
                              </add>
                              <sin>
                                <sub>
                                  <cos>
                                    <pi/>
                                  </cos>
                                  <mul>
                                    <pi/>
                                    <const value="0.11643924536126882"/>
                                  </mul>
                                </sub>
                              </sin>
                            </div>
                          </sin>
                        </cos>
                        <time/>
                      </sub>
                    </sub>
                  </cos>
                </cos>
                <pi/>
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
  <genotype version="1" fitness="199.7282495281621" gait="sidewinding">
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
                        <pi/>
                        <mul>
                          <segment/>
                          <const value="0.2448843193589496"/>
                        </mul>
                      </add>
                      <sub>
                        <cos>
                          <sin>
                            <div>
                              <add>
                                <sub>
                                  <sub>
                                    <div>
                                      <segment/>
                                      <const value="1.7306323622997986"/>
                                    </div>
                                    <segment/>
                                  </sub>
                                  <sin>
                                    <sub>
                                      <time/>
                                      <pi/>
                                    </sub>
                                  </sin>
                                </sub>
                                <div>
                                  <time/>
                                  <pi/>
                                </div>
                              </add>
                              <sin>
                                <sub>
                                  <cos>
                                    <pi/>
                                  </cos>
                                  <mul>
                                    <pi/>
                                    <const value="0.11643924536126882"/>
                                  </mul>
                                </sub>
                              </sin>
                            </div>
                          </sin>
                        </cos>
                        <time/>
                      </sub>
                    </sub>
                  </cos>
                </cos>
                <pi/>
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
  <genotype version="1" fitness="198.90471307861583" gait="sidewinding">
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
                      <sin>
                        <time/>
                      </sin>
                      <sub>
                        <div>
                          <time/>
                          <cos>
                            <const value="1.4661089754538856"/>
                          </cos>
                        </div>
                        <sub>
                          <time/>
                          <const value="1.8972155153142285"/>
                        </sub>
                      </sub>
                    </sub>
                  </cos>
                </cos>
                <pi/>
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
  <genotype version="1" fitness="195.49031553287307" gait="tumbling">
    <horizontal>
      <sub>
        <div>
          <add>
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
                  <time/>
                  <pi/>
                </mul>
              </sub>
              <sub>
                <sub>
                  <div>
                    <add>
                      <sub>
                        <pi/>
                        <segment/>
                      </sub>
                      <div>
                        <cos>
                          <const value="1.3532737594188071"/>
                        </cos>
                        <pi/>
                      </div>
                    </add>
                    <sin>
                      <sub>
                        <cos>
                          <const value="1.682813784291777"/>
                        </cos>
                        <mul>
                          <pi/>
                          <const value="0.11643924536126882"/>
                        </mul>
                      </sub>
                    </sin>
                  </div>
                  <segment/>
                </sub>
                <sin>
                  <sub>
                    <pi/>
                    <time/>
                  </sub>
                </sin>
              </sub>
            </add>
            <mul>
              <div>
                <pi/>
                <const value="0.43007535306530875"/>
              </div>
              <add>
                <const value="0.6986665603419586"/>
                <time/>
              </add>
            </mul>
          </add>
          <cos>
            <sub>
              <div>
                <segment/>
                <const value="1.7306323622997986"/>
              </div>
              <add>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
                <sub>
                  <time/>
                  <const value="1.8972155153142285"/>
                </sub>
              </add>
            </sub>
          </cos>
        </div>
        <cos>
          <pi/>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <const value="0.5865597836000342"/>
        <adf/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="191.37886507137554" gait="sidewinding">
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
                        <pi/>
                        <mul>
                          <segment/>
                          <const value="0.2448843193589496"/>
                        </mul>
                      </add>
                      <sub>
                        <cos>
                          <pi/>
                        </cos>
                        <time/>
                      </sub>
                    </sub>
                  </cos>
                </cos>
                <pi/>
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
