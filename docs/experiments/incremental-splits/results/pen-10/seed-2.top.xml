<population size="6">
  <genotype version="1" fitness="47.832979346109404">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <const value="1.196785684183289"/>
              <pi/>
            </div>
            <add>
              <sub>
                <time/>
                <segment/>
              </sub>
              <sin>
                <add>
                  <mul>
                    <const value="0.5937442491056559"/>
                    <const value="0.0046123986023562935"/>
                  </mul>
                  <mul>
                    <time/>
                    <const value="0.5687543394386756"/>
                  </mul>
                </add>
              </sin>
            </add>
          </mul>
          <sub>
            <mul>
              <time/>
              <const value="0.5687543394386756"/>
            </mul>
            <sub>
              <segment/>
              <time/>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="47.75071879615698">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <const value="1.196785684183289"/>
              <pi/>
            </div>
            <add>
              <sub>
                <time/>
                <segment/>
              </sub>
              <sin>
                <add>
                  <mul>
                    <div>
                      <const value="0.20527271689529014"/>
                      <const value="0.8327109488159687"/>
                    </div>
                    <mul>
                      <const value="0.5937442491056559"/>
                      <const value="0.0046123986023562935"/>
                    </mul>
                  </mul>
                  <mul>
                    <time/>
                    <const value="0.5687543394386756"/>
                  </mul>
                </add>
              </sin>
            </add>
          </mul>
          <sub>
            <mul>
              <time/>
              <const value="0.5687543394386756"/>
            </mul>
            <sub>
              <segment/>
              <time/>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="47.60570595815397">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <const value="1.196785684183289"/>
              <pi/>
            </div>
            <add>
              <sub>
                <time/>
                <segment/>
              </sub>
              <sin>
                <add>
                  <mul>
                    <const value="0.5937442491056559"/>
                    <const value="0.0046123986023562935"/>
                  </mul>
                  <mul>
                    <div>
                      <segment/>
                      <add>
                        <div>
                          <const value="1.5499037676749678"/>
                          <cos>
                            <segment/>
                          </cos>
                        </div>
                        <cos>
                          <const value="0.8327109488159687"/>
                        </cos>
                      </add>
                    </div>
                    <add>
                      <mul>
                        <const value="1.8131387668507357"/>
                        <const value="0.0046123986023562935"/>
                      </mul>
                      <mul>
                        <const value="0.5937442491056559"/>
                        <const value="0.20527271689529014"/>
                      </mul>
                    </add>
                  </mul>
                </add>
              </sin>
            </add>
          </mul>
          <sub>
            <mul>
              <time/>
              <const value="0.5687543394386756"/>
            </mul>
            <sub>
              <segment/>
              <time/>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="47.54745190639958">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <const value="1.196785684183289"/>
              <pi/>
            </div>
            <add>
              <sub>
                <time/>
                <segment/>
              </sub>
              <sin>
                <time/>
              </sin>
            </add>
          </mul>
          <sub>
            <mul>
              <time/>
              <const value="0.5687543394386756"/>
            </mul>
            <sub>
              <segment/>
              <time/>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="46.69612652878012">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <const value="0.5687543394386756"/>
          </mul>
          <sub>
            <mul>
              <time/>
              <pi/>
            </mul>
            <sub>
              <mul>
                <time/>
                <const value="1.9837977171952677"/>
              </mul>
              <sub>
                <mul>
                  <div>
                    <const value="1.196785684183289"/>
                    <pi/>
                  </div>
                  <add>
                    <sub>
                      <mul>
                        <time/>
                        <pi/>
                      </mul>
                      <sub>
                        <pi/>
                        <sub>
                          <mul>
                            <div>
                              <const value="0.20527271689529014"/>
                              <pi/>
                            </div>
                            <mul>
                              <div>
                                <const value="0.20527271689529014"/>
                                <const value="0.8327109488159687"/>
                              </div>
                              <pi/>
                            </mul>
                          </mul>
                          <sub>
                            <pi/>
                            <sub>
                              <time/>
                              <segment/>
                            </sub>
                          </sub>
                        </sub>
                      </sub>
                    </sub>
                    <sin>
                      <div>
                        <const value="0.5937442491056559"/>
                        <time/>
                      </div>
                    </sin>
                  </add>
                </mul>
                <sub>
                  <mul>
                    <const value="0.5937442491056559"/>
                    <const value="0.0046123986023562935"/>
                  </mul>
                  <sub>
                    <mul>
                      <time/>
                      <const value="1.9837977171952677"/>
                    </mul>
                    <sub>
                      <mul>
                        <time/>
                        <const value="0.5687543394386756"/>
                      </mul>
                      <sub>
                        <segment/>
                        <time/>
                      </sub>
                    </sub>
                  </sub>
                </sub>
              </sub>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="46.11216164554864">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <pi/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <time/>
              <pi/>
            </mul>
            <sub>
              <mul>
                <time/>
                <const value="1.9837977171952677"/>
              </mul>
              <sub>
                <mul>
                  <div>
                    <const value="0.20527271689529014"/>
                    <const value="0.8327109488159687"/>
                  </div>
                  <add>
                    <sub>
                      <time/>
                      <segment/>
                    </sub>
                    <sin>
                      <div>
                        <const value="0.5937442491056559"/>
                        <time/>
                      </div>
                    </sin>
                  </add>
                </mul>
                <sub>
                  <mul>
                    <const value="0.5937442491056559"/>
                    <const value="0.0046123986023562935"/>
                  </mul>
                  <sub>
                    <mul>
                      <time/>
                      <const value="1.9837977171952677"/>
                    </mul>
                    <sub>
                      <mul>
                        <time/>
                        <const value="0.5687543394386756"/>
                      </mul>
                      <sub>
                        <segment/>
                        <time/>
                      </sub>
                    </sub>
                  </sub>
                </sub>
              </sub>
            </sub>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
