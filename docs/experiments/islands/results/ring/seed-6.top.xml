<population size="6">
  <genotype version="1" fitness="348.2364890218544" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <sin>
            <const value="0.5458385327989621"/>
          </sin>
          <sub>
            <add>
              <segment/>
              <add>
                <sin>
                  <pi/>
                </sin>
                <mul>
                  <sub>
                    <const value="0.18162298384019637"/>
                    <const value="1.6280778527777504"/>
                  </sub>
                  <add>
                    <sin>
                      <pi/>
                    </sin>
                    <sub>
                      <add>
                        <segment/>
                        <add>
                          <sin>
                            <const value="0.5458385327989621"/>
                          </sin>
                          <mul>
                            <sub>
                              <const value="0.18162298384019637"/>
                              <const value="1.6280778527777504"/>
                            </sub>
                            <add>
                              <time/>
                              <time/>
                            </add>
                          </mul>
                        </add>
                      </add>
                      <add>
                        <time/>
                        <time/>
                      </add>
                    </sub>
                  </add>
                </mul>
              </add>
            </add>
            <add>
              <time/>
              <time/>
            </add>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <cos>
            <const value="0.3399837225177931"/>
          </cos>
        </mul>
        <mul>
          <const value="0.8671296653595564"/>
          <pi/>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="346.92323432722714" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <sin>
            <sin>
              <sin>
                <const value="1.0992987631125104"/>
              </sin>
            </sin>
          </sin>
          <sub>
            <add>
              <segment/>
              <add>
                <sin>
                  <const value="0.3476650857549284"/>
                </sin>
                <mul>
                  <sub>
                    <const value="0.18162298384019637"/>
                    <const value="1.6280778527777504"/>
                  </sub>
                  <add>
                    <sin>
                      <const value="0.5458385327989621"/>
                    </sin>
                    <sub>
                      <add>
                        <segment/>
                        <add>
                          <sin>
                            <const value="0.5458385327989621"/>
                          </sin>
                          <mul>
                            <sub>
                              <const value="0.18162298384019637"/>
                              <const value="1.6280778527777504"/>
                            </sub>
                            <add>
                              <time/>
                              <time/>
                            </add>
                          </mul>
                        </add>
                      </add>
                      <add>
                        <time/>
                        <time/>
                      </add>
                    </sub>
                  </add>
                </mul>
              </add>
            </add>
            <add>
              <time/>
              <time/>
            </add>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <mul>
          <const value="0.8671296653595564"/>
          <pi/>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="346.92323432722714" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <sin>
            <sin>
              <sin>
                <const value="1.0992987631125104"/>
              </sin>
            </sin>
          </sin>
          <sub>
            <add>
              <segment/>
              <add>
                <sin>
                  <const value="0.3476650857549284"/>
                </sin>
                <mul>
                  <sub>
                    <const value="0.18162298384019637"/>
                    <const value="1.6280778527777504"/>
                  </sub>
                  <add>
                    <sin>
                      <const value="0.5458385327989621"/>
                    </sin>
                    <sub>
                      <add>
                        <segment/>
                        <add>
                          <sin>
                            <const value="0.5458385327989621"/>
                          </sin>
                          <mul>
                            <sub>
                              <const value="0.18162298384019637"/>
                              <const value="1.6280778527777504"/>
                            </sub>
                            <add>
                              <time/>
                              <time/>
                            </add>
                          </mul>
                        </add>
                      </add>
                      <add>
                        <time/>
                        <time/>
                      </add>
                    </sub>
                  </add>
                </mul>
              </add>
            </add>
            <add>
              <time/>
              <time/>
            </add>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <cos>
            <sub>
              <segment/>
              <segment/>
            </sub>
          </cos>
        </mul>
        <mul>
          <const value="0.8671296653595564"/>
          <pi/>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="340.757558320475" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <sin>
            <sin>
              <sin>
                <const value="0.5458385327989621"/>
              </sin>
            </sin>
          </sin>
          <sub>
            <add>
              <segment/>
              <add>
                <sin>
                  <const value="0.5458385327989621"/>
                </sin>
                <mul>
                  <sub>
                    <const value="0.18162298384019637"/>
                    <const value="1.6280778527777504"/>
                  </sub>
                  <add>
                    <sin>
                      <const value="0.5458385327989621"/>
                    </sin>
                    <sub>
                      <add>
                        <segment/>
                        <add>
                          <sin>
                            <const value="0.5458385327989621"/>
                          </sin>
                          <mul>
                            <sub>
                              <const value="0.18162298384019637"/>
                              <const value="1.6280778527777504"/>
                            </sub>
                            <add>
                              <time/>
                              <time/>
                            </add>
                          </mul>
                        </add>
                      </add>
                      <add>
                        <time/>
                        <time/>
                      </add>
                    </sub>
                  </add>
                </mul>
              </add>
            </add>
            <add>
              <time/>
              <time/>
            </add>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <cos>
            <sub>
              <segment/>
              <segment/>
            </sub>
          </cos>
        </mul>
        <mul>
          <const value="0.8671296653595564"/>
          <pi/>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="331.738577633029" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <sin>
            <const value="0.5458385327989621"/>
          </sin>
          <sub>
            <add>
              <segment/>
              <add>
                <sin>
                  <const value="0.3476650857549284"/>
                </sin>
                <mul>
                  <sub>
                    <const value="0.18162298384019637"/>
                    <const value="1.6280778527777504"/>
                  </sub>
                  <add>
                    <sin>
                      <const value="0.5458385327989621"/>
                    </sin>
                    <sub>
                      <add>
                        <segment/>
                        <add>
                          <sin>
                            <const value="0.5458385327989621"/>
                          </sin>
                          <mul>
                            <sub>
                              <const value="0.18162298384019637"/>
                              <const value="1.6280778527777504"/>
                            </sub>
                            <add>
                              <time/>
                              <time/>
                            </add>
                          </mul>
                        </add>
                      </add>
                      <add>
                        <time/>
                        <time/>
                      </add>
                    </sub>
                  </add>
                </mul>
              </add>
            </add>
            <add>
              <time/>
              <time/>
            </add>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <cos>
            <const value="0.3399837225177931"/>
          </cos>
        </mul>
        <mul>
          <const value="0.8671296653595564"/>
          <pi/>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="315.9139312801455" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <sin>
            <const value="0.5458385327989621"/>
          </sin>
          <sub>
            <add>
              <segment/>
              <add>
                <sin>
                  <const value="0.5458385327989621"/>
                </sin>
                <mul>
                  <sub>
                    <const value="0.18162298384019637"/>
                    <const value="1.6280778527777504"/>
                  </sub>
                  <add>
                    <sub>
                      <add>
                        <sin>
                          <const value="0.5458385327989621"/>
                        </sin>
                        <sub>
                          <add>
                            <sub>
                              <segment/>
                              <time/>
                            </sub>
                            <const value="0.5458385327989621"/>
                          </add>
                          <add>
                            <time/>
                            <time/>
                          </add>
                        </sub>
                      </add>
                      <add>
                        <time/>
                        <time/>
                      </add>
                    </sub>
                    <const value="0.3476650857549284"/>
                  </add>
                </mul>
              </add>
            </add>
            <add>
              <time/>
              <time/>
            </add>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <cos>
            <div>
              <mul>
                <adf/>
                <cos>
                  <const value="0.3399837225177931"/>
                </cos>
              </mul>
              <mul>
                <adf/>
                <cos>
                  <const value="0.3399837225177931"/>
                </cos>
              </mul>
            </div>
          </cos>
        </mul>
        <mul>
          <const value="0.8671296653595564"/>
          <pi/>
        </mul>
      </div>
    </vertical>
  </genotype>
</population>
