<population size="6">
  <genotype version="1" fitness="212.67955455848016" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <segment/>
            <const value="1.800282100190378"/>
          </div>
          <sub>
            <time/>
            <sub>
              <time/>
              <sub>
                <div>
                  <pi/>
                  <const value="1.4074795850606938"/>
                </div>
                <sub>
                  <const value="1.3964157096148817"/>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                </sub>
              </sub>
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
  <genotype version="1" fitness="205.78152955298188" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <segment/>
            <const value="1.800282100190378"/>
          </div>
          <sub>
            <time/>
            <sub>
              <time/>
              <sub>
                <div>
                  <pi/>
                  <const value="1.4074795850606938"/>
                </div>
                <sub>
                  <const value="0.6986665603419586"/>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                </sub>
              </sub>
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
  <genotype version="1" fitness="199.72584519314776" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <time/>
          <sub>
            <time/>
            <sub>
              <div>
                <segment/>
                <const value="1.800282100190378"/>
              </div>
              <sub>
                <const value="1.5676373563350032"/>
                <mul>
                  <time/>
                  <pi/>
                </mul>
              </sub>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="199.72584518748977" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <segment/>
            <const value="1.800282100190378"/>
          </div>
          <sub>
            <const value="1.5676373563350032"/>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="198.9881933869127" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <segment/>
            <const value="1.800282100190378"/>
          </div>
          <sub>
            <const value="1.3964157096148817"/>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="186.16745445191475" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <time/>
          <sub>
            <div>
              <const value="0.758471281106095"/>
              <sub>
                <div>
                  <segment/>
                  <add>
                    <add>
                      <add>
                        <add>
                          <add>
                            <add>
                              <pi/>
                              <segment/>
                            </add>
                            <mul>
                              <time/>
                              <pi/>
                            </mul>
                          </add>
                          <mul>
                            <mul>
                              <sub>
                                <time/>
                                <time/>
                              </sub>
                              <pi/>
                            </mul>
                            <add>
                              <const value="1.3964157096148817"/>
                              <const value="0.47063927332429234"/>
                            </add>
                          </mul>
                        </add>
                        <const value="0.8013029973047838"/>
                      </add>
                      <mul>
                        <div>
                          <pi/>
                          <const value="0.43007535306530875"/>
                        </div>
                        <add>
                          <const value="1.1928267288669434"/>
                          <time/>
                        </add>
                      </mul>
                    </add>
                    <mul>
                      <time/>
                      <time/>
                    </mul>
                  </add>
                </div>
                <sub>
                  <const value="1.3964157096148817"/>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                </sub>
              </sub>
            </div>
            <sub>
              <time/>
              <sub>
                <div>
                  <const value="0.758471281106095"/>
                  <sub>
                    <div>
                      <segment/>
                      <add>
                        <add>
                          <add>
                            <add>
                              <add>
                                <add>
                                  <pi/>
                                  <segment/>
                                </add>
                                <mul>
                                  <div>
                                    <segment/>
                                    <const value="1.5676373563350032"/>
                                  </div>
                                  <add>
                                    <const value="1.1928267288669434"/>
                                    <time/>
                                  </add>
                                </mul>
                              </add>
                              <mul>
                                <time/>
                                <pi/>
                              </mul>
                            </add>
                            <const value="0.8013029973047838"/>
                          </add>
                          <mul>
                            <div>
                              <segment/>
                              <const value="1.5676373563350032"/>
                            </div>
                            <add>
                              <const value="1.1928267288669434"/>
                              <time/>
                            </add>
                          </mul>
                        </add>
                        <mul>
                          <time/>
                          <time/>
                        </mul>
                      </add>
                    </div>
                    <sub>
                      <const value="1.3964157096148817"/>
                      <mul>
                        <time/>
                        <pi/>
                      </mul>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <div>
                    <segment/>
                    <const value="1.800282100190378"/>
                  </div>
                  <sub>
                    <const value="0.8758057104790349"/>
                    <time/>
                  </sub>
                </sub>
              </sub>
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
</population>
