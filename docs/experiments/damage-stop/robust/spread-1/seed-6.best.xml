<genotype version="1" fitness="219.23894762750683" generation="25" gait="sidewinding" sidewinding_index="0.9984">
  <horizontal>
    <sin>
      <add>
        <time/>
        <add>
          <time/>
          <add>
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
            <div>
              <cos>
                <cos>
                  <sub>
                    <add>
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
                      <mul>
                        <const value="0.18391783954589358"/>
                        <segment/>
                      </mul>
                    </add>
                    <sub>
                      <cos>
                        <sin>
                          <div>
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
                            <mul>
                              <const value="1.6955872207994749"/>
                              <const value="1.2053111757333446"/>
                            </mul>
                          </div>
                        </sin>
                      </cos>
                      <time/>
                    </sub>
                  </sub>
                </cos>
              </cos>
              <mul>
                <segment/>
                <segment/>
              </mul>
            </div>
          </add>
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
