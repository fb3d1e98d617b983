<population size="6">
  <genotype version="1" fitness="212.36826325868765" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <mul>
                  <time/>
                  <const value="0.8484339754516539"/>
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
              <time/>
              <time/>
            </div>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <sub>
            <cos>
              <segment/>
            </cos>
            <sub>
              <adf/>
              <adf/>
            </sub>
          </sub>
        </cos>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="208.50577397659956" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <mul>
                  <time/>
                  <const value="0.8484339754516539"/>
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
              <time/>
              <time/>
            </div>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <sub>
            <add>
              <cos>
                <sub>
                  <const value="1.788145209375043"/>
                  <time/>
                </sub>
              </cos>
              <sub>
                <sub>
                  <cos>
                    <sub>
                      <sub>
                        <adf/>
                        <const value="1.3038881321356992"/>
                      </sub>
                      <time/>
                    </sub>
                  </cos>
                  <mul>
                    <mul>
                      <adf/>
                      <pi/>
                    </mul>
                    <const value="0.43424253666764145"/>
                  </mul>
                </sub>
                <add>
                  <segment/>
                  <const value="1.9911718786817771"/>
                </add>
              </sub>
            </add>
            <sin>
              <sub>
                <adf/>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
            </sin>
          </sub>
        </cos>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="207.56872833217847" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <mul>
                  <time/>
                  <const value="0.8484339754516539"/>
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
              <time/>
              <time/>
            </div>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <const value="0.43424253666764145"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="204.79116323147073" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <mul>
                  <time/>
                  <const value="0.8484339754516539"/>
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
              <time/>
              <time/>
            </div>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <sub>
            <const value="0.6393635997049214"/>
            <sub>
              <cos>
                <sub>
                  <add>
                    <cos>
                      <const value="0.1803816918861585"/>
                    </cos>
                    <sin>
                      <mul>
                        <pi/>
                        <pi/>
                      </mul>
                    </sin>
                  </add>
                  <sub>
                    <adf/>
                    <adf/>
                  </sub>
                </sub>
              </cos>
              <mul>
                <adf/>
                <pi/>
              </mul>
            </sub>
          </sub>
        </cos>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="201.58028969504016" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <mul>
                  <time/>
                  <const value="0.8484339754516539"/>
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
              <time/>
              <time/>
            </div>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <sub>
            <add>
              <cos>
                <sub>
                  <const value="1.788145209375043"/>
                  <time/>
                </sub>
              </cos>
              <sub>
                <sub>
                  <cos>
                    <sub>
                      <add>
                        <cos>
                          <const value="0.1803816918861585"/>
                        </cos>
                        <sin>
                          <mul>
                            <adf/>
                            <pi/>
                          </mul>
                        </sin>
                      </add>
                      <sub>
                        <adf/>
                        <adf/>
                      </sub>
                    </sub>
                  </cos>
                  <mul>
                    <mul>
                      <adf/>
                      <pi/>
                    </mul>
                    <const value="0.43424253666764145"/>
                  </mul>
                </sub>
                <add>
                  <segment/>
                  <const value="1.9911718786817771"/>
                </add>
              </sub>
            </add>
            <sin>
              <sub>
                <adf/>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
            </sin>
          </sub>
        </cos>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="201.2447286833915" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <mul>
                  <time/>
                  <const value="0.8484339754516539"/>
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
              <time/>
              <time/>
            </div>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <sub>
            <add>
              <cos>
                <sub>
                  <cos>
                    <adf/>
                  </cos>
                  <const value="0.5682704468348103"/>
                </sub>
              </cos>
              <sub>
                <sub>
                  <cos>
                    <sub>
                      <add>
                        <cos>
                          <const value="0.1803816918861585"/>
                        </cos>
                        <sin>
                          <mul>
                            <adf/>
                            <pi/>
                          </mul>
                        </sin>
                      </add>
                      <sub>
                        <adf/>
                        <adf/>
                      </sub>
                    </sub>
                  </cos>
                  <mul>
                    <mul>
                      <add>
                        <time/>
                        <adf/>
                      </add>
                      <adf/>
                    </mul>
                    <const value="0.43424253666764145"/>
                  </mul>
                </sub>
                <add>
                  <segment/>
                  <const value="1.9911718786817771"/>
                </add>
              </sub>
            </add>
            <sin>
              <sub>
                <adf/>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
            </sin>
          </sub>
        </cos>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </sub>
    </vertical>
  </genotype>
</population>
