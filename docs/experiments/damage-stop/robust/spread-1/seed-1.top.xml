<population size="6">
  <genotype version="1" fitness="218.24497420758405" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <div>
              <segment/>
              <const value="1.7306323622997986"/>
            </div>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <sub>
                <time/>
                <pi/>
              </sub>
            </add>
          </sub>
          <div>
            <cos>
              <const value="1.0913356688191762"/>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <adf/>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="208.64586592705385" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <sub>
                <add>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <mul>
                    <pi/>
                    <div>
                      <time/>
                      <const value="1.271994687468961"/>
                    </div>
                  </mul>
                </add>
                <time/>
              </sub>
              <div>
                <cos>
                  <mul>
                    <div>
                      <segment/>
                      <const value="1.1536885634610377"/>
                    </div>
                    <div>
                      <const value="1.644431608548567"/>
                      <pi/>
                    </div>
                  </mul>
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
                <mul>
                  <sub>
                    <add>
                      <sub>
                        <div>
                          <segment/>
                          <const value="1.7306323622997986"/>
                        </div>
                        <segment/>
                      </sub>
                      <div>
                        <time/>
                        <cos>
                          <mul>
                            <const value="0.5852426829227912"/>
                            <pi/>
                          </mul>
                        </cos>
                      </div>
                    </add>
                    <sub>
                      <add>
                        <mul>
                          <pi/>
                          <time/>
                        </mul>
                        <mul>
                          <const value="1.1961570131872994"/>
                          <pi/>
                        </mul>
                      </add>
                      <mul>
                        <const value="0.7427194345546417"/>
                        <segment/>
                      </mul>
                    </sub>
                  </sub>
                  <cos>
                    <cos>
                      <const value="1.1914998825574066"/>
                    </cos>
                  </cos>
                </mul>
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
            <const value="0.7727211075953195"/>
          </mul>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="207.79883280802474" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <sub>
                <add>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <mul>
                    <pi/>
                    <div>
                      <time/>
                      <const value="1.271994687468961"/>
                    </div>
                  </mul>
                </add>
                <time/>
              </sub>
              <div>
                <cos>
                  <mul>
                    <div>
                      <segment/>
                      <const value="1.1536885634610377"/>
                    </div>
                    <div>
                      <const value="1.644431608548567"/>
                      <pi/>
                    </div>
                  </mul>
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
              <const value="1.874562427737002"/>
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
            <const value="0.7727211075953195"/>
          </mul>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="206.66908072340615" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <sub>
            <div>
              <segment/>
              <const value="1.7306323622997986"/>
            </div>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <cos>
                <const value="1.874562427737002"/>
              </cos>
            </add>
          </sub>
          <div>
            <const value="0.017249926446995634"/>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <adf/>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="198.6940996434756" gait="tumbling">
    <horizontal>
      <sub>
        <div>
          <add>
            <add>
              <sub>
                <add>
                  <sub>
                    <add>
                      <mul>
                        <const value="1.9581104448851177"/>
                        <time/>
                      </mul>
                      <sub>
                        <time/>
                        <pi/>
                      </sub>
                    </add>
                    <mul>
                      <mul>
                        <const value="1.9581104448851177"/>
                        <segment/>
                      </mul>
                      <cos>
                        <cos>
                          <pi/>
                        </cos>
                      </cos>
                    </mul>
                  </sub>
                  <div>
                    <time/>
                    <cos>
                      <mul>
                        <div>
                          <segment/>
                          <const value="1.1536885634610377"/>
                        </div>
                        <div>
                          <const value="1.644431608548567"/>
                          <pi/>
                        </div>
                      </mul>
                    </cos>
                  </div>
                </add>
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
                      <pi/>
                    </sub>
                  </add>
                </sub>
              </sub>
              <sub>
                <sub>
                  <add>
                    <mul>
                      <pi/>
                      <div>
                        <time/>
                        <const value="1.271994687468961"/>
                      </div>
                    </mul>
                    <mul>
                      <time/>
                      <pi/>
                    </mul>
                  </add>
                  <time/>
                </sub>
                <sin>
                  <add>
                    <sub>
                      <add>
                        <mul>
                          <pi/>
                          <div>
                            <time/>
                            <const value="1.271994687468961"/>
                          </div>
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
                        <time/>
                      </cos>
                      <pi/>
                    </div>
                  </add>
                </sin>
              </sub>
            </add>
            <mul>
              <div>
                <segment/>
                <const value="1.7306323622997986"/>
              </div>
              <add>
                <add>
                  <sub>
                    <const value="1.6829178524684838"/>
                    <time/>
                  </sub>
                  <sub>
                    <time/>
                    <pi/>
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
            </mul>
          </add>
          <cos>
            <sub>
              <div>
                <segment/>
                <const value="1.782254574746251"/>
              </div>
              <add>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
                <sub>
                  <time/>
                  <pi/>
                </sub>
              </add>
            </sub>
          </cos>
        </div>
        <cos>
          <cos>
            <time/>
          </cos>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <const value="0.7145654608490188"/>
        <adf/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="190.33407732286264" gait="tumbling">
    <horizontal>
      <sub>
        <div>
          <add>
            <add>
              <sub>
                <const value="0.43007535306530875"/>
                <time/>
              </sub>
              <sub>
                <sub>
                  <sub>
                    <sub>
                      <pi/>
                      <segment/>
                    </sub>
                    <div>
                      <segment/>
                      <const value="1.3532737594188071"/>
                    </div>
                  </sub>
                  <div>
                    <time/>
                    <cos>
                      <const value="1.3532737594188071"/>
                    </cos>
                  </div>
                </sub>
                <sin>
                  <add>
                    <sub>
                      <add>
                        <sub>
                          <add>
                            <mul>
                              <time/>
                              <pi/>
                            </mul>
                            <mul>
                              <pi/>
                              <div>
                                <time/>
                                <const value="1.271994687468961"/>
                              </div>
                            </mul>
                          </add>
                          <time/>
                        </sub>
                        <div>
                          <cos>
                            <mul>
                              <div>
                                <segment/>
                                <const value="1.1536885634610377"/>
                              </div>
                              <div>
                                <const value="1.644431608548567"/>
                                <pi/>
                              </div>
                            </mul>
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
                          <mul>
                            <sub>
                              <add>
                                <sub>
                                  <div>
                                    <time/>
                                    <cos>
                                      <const value="1.4661089754538856"/>
                                    </cos>
                                  </div>
                                  <segment/>
                                </sub>
                                <div>
                                  <cos>
                                    <const value="1.1961570131872994"/>
                                  </cos>
                                  <sin>
                                    <div>
                                      <segment/>
                                      <const value="1.7306323622997986"/>
                                    </div>
                                  </sin>
                                </div>
                              </add>
                              <sub>
                                <add>
                                  <mul>
                                    <pi/>
                                    <time/>
                                  </mul>
                                  <mul>
                                    <const value="1.1961570131872994"/>
                                    <pi/>
                                  </mul>
                                </add>
                                <mul>
                                  <const value="0.7427194345546417"/>
                                  <segment/>
                                </mul>
                              </sub>
                            </sub>
                            <cos>
                              <cos>
                                <const value="1.1914998825574066"/>
                              </cos>
                            </cos>
                          </mul>
                        </cos>
                      </cos>
                      <pi/>
                    </div>
                  </add>
                </sin>
              </sub>
            </add>
            <mul>
              <div>
                <pi/>
                <const value="0.43007535306530875"/>
              </div>
              <add>
                <add>
                  <sub>
                    <const value="1.6829178524684838"/>
                    <time/>
                  </sub>
                  <sub>
                    <sub>
                      <div>
                        <time/>
                        <cos>
                          <const value="1.4661089754538856"/>
                        </cos>
                      </div>
                      <segment/>
                    </sub>
                    <sin>
                      <div>
                        <cos>
                          <cos>
                            <time/>
                          </cos>
                        </cos>
                        <cos>
                          <const value="1.3834515487408086"/>
                        </cos>
                      </div>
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
                  <pi/>
                </sub>
              </add>
            </sub>
          </cos>
        </div>
        <cos>
          <mul>
            <sub>
              <add>
                <sub>
                  <add>
                    <time/>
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
                          <mul>
                            <div>
                              <segment/>
                              <const value="1.782254574746251"/>
                            </div>
                            <div>
                              <const value="1.644431608548567"/>
                              <pi/>
                            </div>
                          </mul>
                        </cos>
                        <pi/>
                      </div>
                    </add>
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
                </sub>
                <div>
                  <cos>
                    <const value="1.1961570131872994"/>
                  </cos>
                  <sin>
                    <div>
                      <segment/>
                      <const value="1.7306323622997986"/>
                    </div>
                  </sin>
                </div>
              </add>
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
                  <const value="1.4661089754538856"/>
                  <segment/>
                </mul>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="1.3532737594188071"/>
                <const value="0.28470312052972946"/>
              </mul>
            </cos>
          </mul>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <const value="0.5486783220641105"/>
        <adf/>
      </sub>
    </vertical>
  </genotype>
</population>
