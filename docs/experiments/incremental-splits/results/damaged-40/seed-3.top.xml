<population size="6">
  <genotype version="1" fitness="124.27388707522768">
    <horizontal>
      <sin>
        <mul>
          <sub>
            <sin>
              <mul>
                <sub>
                  <sin>
                    <mul>
                      <sub>
                        <sin>
                          <div>
                            <const value="0.3877179597674367"/>
                            <const value="1.6184954291092264"/>
                          </div>
                        </sin>
                        <add>
                          <pi/>
                          <segment/>
                        </add>
                      </sub>
                      <sin>
                        <sub>
                          <sin>
                            <pi/>
                          </sin>
                          <add>
                            <pi/>
                            <segment/>
                          </add>
                        </sub>
                      </sin>
                    </mul>
                  </sin>
                  <add>
                    <const value="1.4338242675049495"/>
                    <const value="1.6228421545443674"/>
                  </add>
                </sub>
                <sin>
                  <mul>
                    <sub>
                      <sin>
                        <sub>
                          <sin>
                            <time/>
                          </sin>
                          <add>
                            <pi/>
                            <segment/>
                          </add>
                        </sub>
                      </sin>
                      <add>
                        <const value="1.4338242675049495"/>
                        <const value="1.6228421545443674"/>
                      </add>
                    </sub>
                    <sin>
                      <sub>
                        <const value="1.898342941013601"/>
                        <time/>
                      </sub>
                    </sin>
                  </mul>
                </sin>
              </mul>
            </sin>
            <add>
              <pi/>
              <segment/>
            </add>
          </sub>
          <sin>
            <sub>
              <const value="0.2593866772145934"/>
              <time/>
            </sub>
          </sin>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <add>
            <const value="1.5146179750037319"/>
            <cos>
              <mul>
                <mul>
                  <time/>
                  <time/>
                </mul>
                <sub>
                  <adf/>
                  <adf/>
                </sub>
              </mul>
            </cos>
          </add>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="120.8827371941768">
    <horizontal>
      <sin>
        <mul>
          <sub>
            <sin>
              <mul>
                <sub>
                  <sin>
                    <mul>
                      <sub>
                        <sin>
                          <div>
                            <const value="0.3877179597674367"/>
                            <const value="1.6184954291092264"/>
                          </div>
                        </sin>
                        <add>
                          <pi/>
                          <segment/>
                        </add>
                      </sub>
                      <sin>
                        <sub>
                          <sin>
                            <pi/>
                          </sin>
                          <add>
                            <pi/>
                            <segment/>
                          </add>
                        </sub>
                      </sin>
                    </mul>
                  </sin>
                  <add>
                    <const value="1.4338242675049495"/>
                    <const value="1.6228421545443674"/>
                  </add>
                </sub>
                <sin>
                  <mul>
                    <sub>
                      <sin>
                        <sub>
                          <sin>
                            <time/>
                          </sin>
                          <add>
                            <pi/>
                            <segment/>
                          </add>
                        </sub>
                      </sin>
                      <add>
                        <const value="1.4338242675049495"/>
                        <const value="1.6228421545443674"/>
                      </add>
                    </sub>
                    <sin>
                      <sub>
                        <const value="1.898342941013601"/>
                        <time/>
                      </sub>
                    </sin>
                  </mul>
                </sin>
              </mul>
            </sin>
            <add>
              <pi/>
              <segment/>
            </add>
          </sub>
          <sin>
            <sub>
              <const value="0.2593866772145934"/>
              <time/>
            </sub>
          </sin>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <add>
            <const value="1.5146179750037319"/>
            <const value="1.0586434047393813"/>
          </add>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="113.87293906920074">
    <horizontal>
      <sin>
        <mul>
          <sub>
            <sin>
              <mul>
                <sub>
                  <const value="1.898342941013601"/>
                  <time/>
                </sub>
                <sin>
                  <mul>
                    <div>
                      <const value="0.3877179597674367"/>
                      <const value="1.6184954291092264"/>
                    </div>
                    <div>
                      <const value="0.02169218486470692"/>
                      <time/>
                    </div>
                  </mul>
                </sin>
              </mul>
            </sin>
            <add>
              <pi/>
              <segment/>
            </add>
          </sub>
          <sin>
            <sub>
              <const value="0.2593866772145934"/>
              <time/>
            </sub>
          </sin>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <div>
            <adf/>
            <add>
              <const value="1.5146179750037319"/>
              <const value="1.0586434047393813"/>
            </add>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="113.87293906920074">
    <horizontal>
      <sin>
        <mul>
          <sub>
            <sin>
              <mul>
                <sub>
                  <const value="1.898342941013601"/>
                  <time/>
                </sub>
                <sin>
                  <mul>
                    <div>
                      <const value="0.3877179597674367"/>
                      <const value="1.6184954291092264"/>
                    </div>
                    <div>
                      <const value="0.02169218486470692"/>
                      <time/>
                    </div>
                  </mul>
                </sin>
              </mul>
            </sin>
            <add>
              <pi/>
              <segment/>
            </add>
          </sub>
          <sin>
            <sub>
              <const value="0.2593866772145934"/>
              <time/>
            </sub>
          </sin>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <div>
            <adf/>
            <add>
              <const value="1.0586434047393813"/>
              <const value="1.5146179750037319"/>
            </add>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="113.76151605246305">
    <horizontal>
      <sin>
        <mul>
          <sub>
            <sin>
              <mul>
                <sub>
                  <const value="0.2593866772145934"/>
                  <time/>
                </sub>
                <sin>
                  <mul>
                    <sub>
                      <sin>
                        <mul>
                          <sub>
                            <sin>
                              <mul>
                                <sub>
                                  <sin>
                                    <pi/>
                                  </sin>
                                  <add>
                                    <pi/>
                                    <segment/>
                                  </add>
                                </sub>
                                <sin>
                                  <time/>
                                </sin>
                              </mul>
                            </sin>
                            <add>
                              <pi/>
                              <segment/>
                            </add>
                          </sub>
                          <sin>
                            <time/>
                          </sin>
                        </mul>
                      </sin>
                      <pi/>
                    </sub>
                    <sin>
                      <pi/>
                    </sin>
                  </mul>
                </sin>
              </mul>
            </sin>
            <add>
              <pi/>
              <segment/>
            </add>
          </sub>
          <sin>
            <sub>
              <const value="0.2593866772145934"/>
              <time/>
            </sub>
          </sin>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <sin>
            <sin>
              <sin>
                <sin>
                  <div>
                    <adf/>
                    <add>
                      <const value="1.5146179750037319"/>
                      <cos>
                        <mul>
                          <mul>
                            <time/>
                            <time/>
                          </mul>
                          <sub>
                            <adf/>
                            <adf/>
                          </sub>
                        </mul>
                      </cos>
                    </add>
                  </div>
                </sin>
              </sin>
            </sin>
          </sin>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="110.28840779315662">
    <horizontal>
      <sin>
        <mul>
          <sub>
            <sin>
              <div>
                <const value="0.3617062208334987"/>
                <const value="1.6184954291092264"/>
              </div>
            </sin>
            <add>
              <pi/>
              <segment/>
            </add>
          </sub>
          <sin>
            <sub>
              <const value="0.2593866772145934"/>
              <time/>
            </sub>
          </sin>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <sin>
            <sin>
              <sin>
                <sin>
                  <sin>
                    <div>
                      <adf/>
                      <add>
                        <const value="1.5146179750037319"/>
                        <cos>
                          <mul>
                            <mul>
                              <time/>
                              <time/>
                            </mul>
                            <sub>
                              <adf/>
                              <adf/>
                            </sub>
                          </mul>
                        </cos>
                      </add>
                    </div>
                  </sin>
                </sin>
              </sin>
            </sin>
          </sin>
        </sin>
      </sin>
    </vertical>
  </genotype>
</population>
