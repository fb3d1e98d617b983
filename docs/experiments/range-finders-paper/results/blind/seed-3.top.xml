<population size="6">
  <genotype version="1" fitness="74.9516883662994" gait="undulation">
    <horizontal>
      <cos>
        <add>
          <time/>
          <mul>
            <add>
              <sub>
                <div>
                  <time/>
                  <const value="0.6098456747951388"/>
                </div>
                <div>
                  <segment/>
                  <pi/>
                </div>
              </sub>
              <add>
                <sub>
                  <div>
                    <time/>
                    <const value="0.6098456747951388"/>
                  </div>
                  <div>
                    <segment/>
                    <pi/>
                  </div>
                </sub>
                <add>
                  <time/>
                  <segment/>
                </add>
              </add>
            </add>
            <add>
              <cos>
                <mul>
                  <const value="1.1061965940414746"/>
                  <const value="0.5412447650023362"/>
                </mul>
              </cos>
              <cos>
                <div>
                  <div>
                    <sin>
                      <mul>
                        <const value="1.1061965940414746"/>
                        <const value="0.5412447650023362"/>
                      </mul>
                    </sin>
                    <pi/>
                  </div>
                  <time/>
                </div>
              </cos>
            </add>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="70.10071756784986" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <time/>
          <mul>
            <add>
              <sub>
                <div>
                  <time/>
                  <const value="0.6098456747951388"/>
                </div>
                <div>
                  <segment/>
                  <pi/>
                </div>
              </sub>
              <add>
                <time/>
                <segment/>
              </add>
            </add>
            <add>
              <cos>
                <div>
                  <div>
                    <sin>
                      <mul>
                        <mul>
                          <const value="0.3300170076762725"/>
                          <const value="0.15340667566659683"/>
                        </mul>
                        <add>
                          <cos>
                            <div>
                              <time/>
                              <const value="0.6098456747951388"/>
                            </div>
                          </cos>
                          <cos>
                            <div>
                              <time/>
                              <const value="0.6098456747951388"/>
                            </div>
                          </cos>
                        </add>
                      </mul>
                    </sin>
                    <pi/>
                  </div>
                  <time/>
                </div>
              </cos>
              <cos>
                <mul>
                  <const value="1.1061965940414746"/>
                  <const value="0.8808274614019245"/>
                </mul>
              </cos>
            </add>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="65.99413368221619" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <div>
                <div>
                  <sin>
                    <time/>
                  </sin>
                  <pi/>
                </div>
                <pi/>
              </div>
            </cos>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.8808274614019245"/>
              </mul>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <const value="1.8473373823170873"/>
          <adf/>
        </mul>
        <div>
          <cos>
            <add>
              <add>
                <segment/>
                <segment/>
              </add>
              <adf/>
            </add>
          </cos>
          <add>
            <segment/>
            <time/>
          </add>
        </div>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="64.47390393801486" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <time/>
          <mul>
            <add>
              <sub>
                <div>
                  <time/>
                  <const value="0.6098456747951388"/>
                </div>
                <div>
                  <segment/>
                  <pi/>
                </div>
              </sub>
              <add>
                <time/>
                <segment/>
              </add>
            </add>
            <add>
              <cos>
                <mul>
                  <const value="1.1061965940414746"/>
                  <const value="0.5412447650023362"/>
                </mul>
              </cos>
              <cos>
                <mul>
                  <const value="1.1061965940414746"/>
                  <const value="0.8808274614019245"/>
                </mul>
              </cos>
            </add>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="63.39179064877783" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <time/>
          <mul>
            <add>
              <sub>
                <div>
                  <time/>
                  <const value="0.6098456747951388"/>
                </div>
                <div>
                  <segment/>
                  <pi/>
                </div>
              </sub>
              <add>
                <time/>
                <segment/>
              </add>
            </add>
            <add>
              <cos>
                <div>
                  <div>
                    <sin>
                      <mul>
                        <mul>
                          <const value="0.3300170076762725"/>
                          <const value="0.15340667566659683"/>
                        </mul>
                        <add>
                          <cos>
                            <div>
                              <time/>
                              <const value="0.6098456747951388"/>
                            </div>
                          </cos>
                          <sin>
                            <const value="1.600731039674888"/>
                          </sin>
                        </add>
                      </mul>
                    </sin>
                    <pi/>
                  </div>
                  <time/>
                </div>
              </cos>
              <cos>
                <mul>
                  <const value="1.1061965940414746"/>
                  <const value="0.8808274614019245"/>
                </mul>
              </cos>
            </add>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="61.41872230003549" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <time/>
          <mul>
            <add>
              <sub>
                <div>
                  <time/>
                  <const value="0.6098456747951388"/>
                </div>
                <div>
                  <segment/>
                  <pi/>
                </div>
              </sub>
              <add>
                <time/>
                <segment/>
              </add>
            </add>
            <add>
              <cos>
                <mul>
                  <const value="1.1061965940414746"/>
                  <const value="0.5412447650023362"/>
                </mul>
              </cos>
              <cos>
                <mul>
                  <const value="0.6098456747951388"/>
                  <const value="0.6098456747951388"/>
                </mul>
              </cos>
            </add>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
