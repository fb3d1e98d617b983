<population size="6">
  <genotype version="1" fitness="92.02765056048321" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <const value="1.5765807185600784"/>
                  <add>
                    <time/>
                    <add>
                      <sub>
                        <const value="0.9477216009181264"/>
                        <time/>
                      </sub>
                      <add>
                        <div>
                          <segment/>
                          <segment/>
                        </div>
                        <div>
                          <segment/>
                          <segment/>
                        </div>
                      </add>
                    </add>
                  </add>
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
                <adf/>
              </cos>
              <add>
                <segment/>
                <adf/>
              </add>
            </sub>
          </cos>
          <sub>
            <sub>
              <const value="0.16620624971465414"/>
              <adf/>
            </sub>
            <add>
              <div>
                <adf/>
                <cos>
                  <cos>
                    <const value="1.3209380037964829"/>
                  </cos>
                </cos>
              </div>
              <sub>
                <const value="1.0721295664716988"/>
                <segment/>
              </sub>
            </add>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="76.29975549432363" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <pi/>
                <add>
                  <const value="1.5765807185600784"/>
                  <add>
                    <time/>
                    <add>
                      <sub>
                        <const value="0.9477216009181264"/>
                        <time/>
                      </sub>
                      <add>
                        <const value="1.6431757720343576"/>
                        <const value="1.5987954475164698"/>
                      </add>
                    </add>
                  </add>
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
                <cos>
                  <const value="1.3209380037964829"/>
                </cos>
              </cos>
              <div>
                <adf/>
                <cos>
                  <cos>
                    <add>
                      <add>
                        <cos>
                          <sub>
                            <cos>
                              <adf/>
                            </cos>
                            <add>
                              <segment/>
                              <adf/>
                            </add>
                          </sub>
                        </cos>
                        <sub>
                          <sub>
                            <const value="0.16620624971465414"/>
                            <add>
                              <pi/>
                              <div>
                                <segment/>
                                <const value="0.30830499897538344"/>
                              </div>
                            </add>
                          </sub>
                          <add>
                            <div>
                              <adf/>
                              <cos>
                                <cos>
                                  <const value="1.3209380037964829"/>
                                </cos>
                              </cos>
                            </div>
                            <sub>
                              <const value="1.0721295664716988"/>
                              <segment/>
                            </sub>
                          </add>
                        </sub>
                      </add>
                      <mul>
                        <cos>
                          <const value="0.6243693716398335"/>
                        </cos>
                        <pi/>
                      </mul>
                    </add>
                  </cos>
                </cos>
              </div>
            </sub>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <const value="0.6243693716398335"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="75.5677645929057" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <pi/>
              <add>
                <time/>
                <add>
                  <add>
                    <const value="1.6431757720343576"/>
                    <const value="1.5987954475164698"/>
                  </add>
                  <time/>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <add>
              <cos>
                <const value="0.42739377603521755"/>
              </cos>
              <add>
                <add>
                  <cos>
                    <cos>
                      <add>
                        <add>
                          <cos>
                            <sub>
                              <cos>
                                <adf/>
                              </cos>
                              <add>
                                <segment/>
                                <adf/>
                              </add>
                            </sub>
                          </cos>
                          <sub>
                            <sub>
                              <const value="0.16620624971465414"/>
                              <add>
                                <pi/>
                                <div>
                                  <segment/>
                                  <const value="0.30830499897538344"/>
                                </div>
                              </add>
                            </sub>
                            <add>
                              <div>
                                <adf/>
                                <cos>
                                  <cos>
                                    <const value="1.3209380037964829"/>
                                  </cos>
                                </cos>
                              </div>
                              <sub>
                                <const value="1.0721295664716988"/>
                                <segment/>
                              </sub>
                            </add>
                          </sub>
                        </add>
                        <mul>
                          <cos>
                            <const value="0.6243693716398335"/>
                          </cos>
                          <pi/>
                        </mul>
                      </add>
                    </cos>
                  </cos>
                  <add>
                    <segment/>
                    <time/>
                  </add>
                </add>
                <mul>
                  <cos>
                    <cos>
                      <const value="0.6243693716398335"/>
                    </cos>
                  </cos>
                  <pi/>
                </mul>
              </add>
            </add>
            <mul>
              <cos>
                <const value="0.6243693716398335"/>
              </cos>
              <add>
                <segment/>
                <time/>
              </add>
            </mul>
          </add>
          <mul>
            <cos>
              <const value="0.720292666186434"/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="73.99108003320202" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <pi/>
                <add>
                  <const value="1.5765807185600784"/>
                  <add>
                    <time/>
                    <add>
                      <sub>
                        <const value="0.9477216009181264"/>
                        <time/>
                      </sub>
                      <add>
                        <const value="1.6431757720343576"/>
                        <const value="1.5987954475164698"/>
                      </add>
                    </add>
                  </add>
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
                <cos>
                  <const value="1.3209380037964829"/>
                </cos>
              </cos>
              <div>
                <adf/>
                <cos>
                  <cos>
                    <add>
                      <add>
                        <cos>
                          <sub>
                            <cos>
                              <adf/>
                            </cos>
                            <add>
                              <segment/>
                              <adf/>
                            </add>
                          </sub>
                        </cos>
                        <sub>
                          <sub>
                            <const value="0.16620624971465414"/>
                            <add>
                              <pi/>
                              <div>
                                <segment/>
                                <const value="0.30830499897538344"/>
                              </div>
                            </add>
                          </sub>
                          <add>
                            <div>
                              <adf/>
                              <cos>
                                <cos>
                                  <const value="1.3209380037964829"/>
                                </cos>
                              </cos>
                            </div>
                            <sub>
                              <const value="1.0721295664716988"/>
                              <segment/>
                            </sub>
                          </add>
                        </sub>
                      </add>
                      <mul>
                        <cos>
                          <div>
                            <sin>
                              <add>
                                <const value="0.04270401269658919"/>
                                <adf/>
                              </add>
                            </sin>
                            <mul>
                              <cos>
                                <cos>
                                  <const value="0.6243693716398335"/>
                                </cos>
                              </cos>
                              <time/>
                            </mul>
                          </div>
                        </cos>
                        <pi/>
                      </mul>
                    </add>
                  </cos>
                </cos>
              </div>
            </sub>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <const value="0.6243693716398335"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="72.76213466802359" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <pi/>
              <add>
                <time/>
                <add>
                  <add>
                    <const value="1.6431757720343576"/>
                    <const value="1.5987954475164698"/>
                  </add>
                  <time/>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <add>
              <cos>
                <const value="0.42739377603521755"/>
              </cos>
              <add>
                <add>
                  <cos>
                    <cos>
                      <add>
                        <add>
                          <cos>
                            <sub>
                              <cos>
                                <adf/>
                              </cos>
                              <add>
                                <segment/>
                                <adf/>
                              </add>
                            </sub>
                          </cos>
                          <sub>
                            <sub>
                              <const value="0.16620624971465414"/>
                              <add>
                                <pi/>
                                <div>
                                  <segment/>
                                  <const value="0.30830499897538344"/>
                                </div>
                              </add>
                            </sub>
                            <add>
                              <cos>
                                <const value="0.42739377603521755"/>
                              </cos>
                              <sub>
                                <div>
                                  <segment/>
                                  <const value="0.6650056056888167"/>
                                </div>
                                <adf/>
                              </sub>
                            </add>
                          </sub>
                        </add>
                        <mul>
                          <cos>
                            <const value="0.6243693716398335"/>
                          </cos>
                          <pi/>
                        </mul>
                      </add>
                    </cos>
                  </cos>
                  <add>
                    <segment/>
                    <time/>
                  </add>
                </add>
                <mul>
                  <cos>
                    <cos>
                      <const value="0.6243693716398335"/>
                    </cos>
                  </cos>
                  <pi/>
                </mul>
              </add>
            </add>
            <mul>
              <cos>
                <const value="0.6243693716398335"/>
              </cos>
              <add>
                <segment/>
                <time/>
              </add>
            </mul>
          </add>
          <mul>
            <cos>
              <const value="0.720292666186434"/>
            </cos>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="71.61512744691487" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <pi/>
              <add>
                <time/>
                <add>
                  <add>
                    <const value="1.6431757720343576"/>
                    <const value="1.5987954475164698"/>
                  </add>
                  <time/>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <add>
              <cos>
                <const value="0.42739377603521755"/>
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
                      <sub>
                        <div>
                          <adf/>
                          <cos>
                            <sin>
                              <mul>
                                <time/>
                                <adf/>
                              </mul>
                            </sin>
                          </cos>
                        </div>
                        <adf/>
                      </sub>
                      <segment/>
                    </add>
                  </add>
                </add>
                <mul>
                  <cos>
                    <sin>
                      <mul>
                        <time/>
                        <adf/>
                      </mul>
                    </sin>
                  </cos>
                  <pi/>
                </mul>
              </add>
            </add>
            <mul>
              <cos>
                <const value="0.42739377603521755"/>
              </cos>
              <add>
                <segment/>
                <time/>
              </add>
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
</population>
