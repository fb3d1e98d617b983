<population size="6">
  <genotype version="1" fitness="280.55548266538005" gait="tumbling">
    <horizontal>
      <cos>
        <mul>
          <sub>
            <add>
              <sub>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                </add>
                <mul>
                  <mul>
                    <const value="0.5733234249649499"/>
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
                <segment/>
                <const value="1.3532737594188071"/>
              </div>
            </add>
            <sub>
              <sub>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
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
              </sub>
              <time/>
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
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf/>
          <pi/>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="280.55547943869425" gait="tumbling">
    <horizontal>
      <cos>
        <mul>
          <sub>
            <add>
              <sub>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                </add>
                <mul>
                  <mul>
                    <const value="0.5733234249649499"/>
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
                <segment/>
                <const value="1.3532737594188071"/>
              </div>
            </add>
            <sub>
              <sub>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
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
              </sub>
              <time/>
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
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="261.26095047179666" gait="tumbling">
    <horizontal>
      <cos>
        <mul>
          <sub>
            <add>
              <sub>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                </add>
                <mul>
                  <mul>
                    <const value="0.5733234249649499"/>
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
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
            </add>
            <sub>
              <sub>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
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
              </sub>
              <time/>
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
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="261.26093826571713" gait="tumbling">
    <horizontal>
      <cos>
        <mul>
          <sub>
            <add>
              <sub>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                </add>
                <mul>
                  <mul>
                    <const value="0.5733234249649499"/>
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
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
            </add>
            <sub>
              <sub>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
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
              </sub>
              <time/>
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
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <time/>
          <sub>
            <time/>
            <adf/>
          </sub>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="224.10963009266675" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
                <sub>
                  <div>
                    <segment/>
                    <const value="1.4708436153728903"/>
                  </div>
                  <sub>
                    <sub>
                      <add>
                        <sub>
                          <add>
                            <time/>
                            <add>
                              <mul>
                                <const value="1.9581104448851177"/>
                                <time/>
                              </mul>
                              <sub>
                                <mul>
                                  <const value="1.9581104448851177"/>
                                  <time/>
                                </mul>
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
                              </sub>
                            </add>
                          </add>
                          <mul>
                            <mul>
                              <const value="0.5733234249649499"/>
                              <segment/>
                            </mul>
                            <cos>
                              <cos>
                                <cos>
                                  <time/>
                                </cos>
                              </cos>
                            </cos>
                          </mul>
                        </sub>
                        <div>
                          <segment/>
                          <const value="1.782254574746251"/>
                        </div>
                      </add>
                      <sub>
                        <sub>
                          <mul>
                            <const value="1.9581104448851177"/>
                            <time/>
                          </mul>
                          <sub>
                            <add>
                              <mul>
                                <pi/>
                                <time/>
                              </mul>
                              <mul>
                                <pi/>
                                <pi/>
                              </mul>
                            </add>
                            <mul>
                              <const value="0.7427194345546417"/>
                              <segment/>
                            </mul>
                          </sub>
                        </sub>
                        <time/>
                      </sub>
                    </sub>
                    <div>
                      <time/>
                      <cos>
                        <const value="1.3532737594188071"/>
                      </cos>
                    </div>
                  </sub>
                </sub>
              </sub>
              <div>
                <cos>
                  <const value="1.1961570131872994"/>
                </cos>
                <pi/>
              </div>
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
  <genotype version="1" fitness="213.51036024091627" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <mul>
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
                <sub>
                  <div>
                    <segment/>
                    <const value="1.4708436153728903"/>
                  </div>
                  <sub>
                    <sub>
                      <add>
                        <sub>
                          <add>
                            <time/>
                            <add>
                              <mul>
                                <const value="1.9581104448851177"/>
                                <time/>
                              </mul>
                              <sub>
                                <mul>
                                  <const value="1.9581104448851177"/>
                                  <time/>
                                </mul>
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
                              </sub>
                            </add>
                          </add>
                          <mul>
                            <mul>
                              <const value="0.5733234249649499"/>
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
                          <segment/>
                          <const value="1.782254574746251"/>
                        </div>
                      </add>
                      <sub>
                        <sub>
                          <mul>
                            <const value="1.9581104448851177"/>
                            <time/>
                          </mul>
                          <sub>
                            <add>
                              <mul>
                                <pi/>
                                <time/>
                              </mul>
                              <mul>
                                <pi/>
                                <pi/>
                              </mul>
                            </add>
                            <mul>
                              <const value="0.7427194345546417"/>
                              <segment/>
                            </mul>
                          </sub>
                        </sub>
                        <time/>
                      </sub>
                    </sub>
                    <div>
                      <time/>
                      <cos>
                        <const value="1.3532737594188071"/>
                      </cos>
                    </div>
                  </sub>
                </sub>
              </sub>
              <div>
                <cos>
                  <const value="1.1961570131872994"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
              <sub>
                <time/>
                <const value="0.28470312052972946"/>
              </sub>
            </sub>
          </sub>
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
