<population size="6">
  <genotype version="1" fitness="256.66300487168263" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <sub>
              <add>
                <mul>
                  <time/>
                  <pi/>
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
                <sub>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <sub>
                    <div>
                      <cos>
                        <sub>
                          <add>
                            <pi/>
                            <mul>
                              <segment/>
                              <pi/>
                            </mul>
                          </add>
                          <sub>
                            <pi/>
                            <segment/>
                          </sub>
                        </sub>
                      </cos>
                      <pi/>
                    </div>
                    <sub>
                      <time/>
                      <add>
                        <pi/>
                        <mul>
                          <pi/>
                          <const value="1.0747726072669814"/>
                        </mul>
                      </add>
                    </sub>
                  </sub>
                </sub>
              </cos>
              <pi/>
            </div>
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
  <genotype version="1" fitness="250.893616222452" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <div>
                <time/>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </div>
              <div>
                <segment/>
                <const value="1.3353096873468608"/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
              <sub>
                <time/>
                <const value="1.0913356688191762"/>
              </sub>
            </sub>
          </sub>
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
  <genotype version="1" fitness="250.893616222452" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <div>
                <time/>
                <mul>
                  <time/>
                  <pi/>
                </mul>
              </div>
              <div>
                <segment/>
                <const value="1.3353096873468608"/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
              <sub>
                <time/>
                <const value="1.0913356688191762"/>
              </sub>
            </sub>
          </sub>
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
  <genotype version="1" fitness="250.893616222452" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <pi/>
            <time/>
          </mul>
          <sub>
            <mul>
              <div>
                <time/>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </div>
              <div>
                <segment/>
                <const value="1.3353096873468608"/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
              <sub>
                <time/>
                <const value="1.0913356688191762"/>
              </sub>
            </sub>
          </sub>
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
  <genotype version="1" fitness="244.56454967837445" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <pi/>
              <const value="0.5852426829227912"/>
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
      <mul>
        <adf/>
        <const value="0.5012203620113118"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="236.19455478547206" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <sub>
              <add>
                <mul>
                  <time/>
                  <pi/>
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
                <sub>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <sub>
                    <div>
                      <cos>
                        <const value="1.0913356688191762"/>
                      </cos>
                      <pi/>
                    </div>
                    <sub>
                      <time/>
                      <add>
                        <pi/>
                        <mul>
                          <pi/>
                          <const value="1.0747726072669814"/>
                        </mul>
                      </add>
                    </sub>
                  </sub>
                </sub>
              </cos>
              <pi/>
            </div>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.7849000812275884"/>
      </mul>
    </vertical>
  </genotype>
</population>
