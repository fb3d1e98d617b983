<genotype version="1" fitness="244.68491406702591" generation="30" gait="sidewinding" sidewinding_index="0.9915">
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
                      <pi/>
                      <mul>
                        <pi/>
                        <time/>
                      </mul>
                    </add>
                    <sub>
                      <cos>
                        <sin>
                          <div>
                            <add>
                              <sub>
                                <add>
                                  <mul>
                                    <pi/>
                                    <const value="0.11643924536126882"/>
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
                                  <const value="1.3532737594188071"/>
                                </cos>
                                <pi/>
                              </div>
                            </add>
                            <sin>
                              <sub>
                                <cos>
                                  <pi/>
                                </cos>
                                <mul>
                                  <pi/>
                                  <const value="0.11643924536126882"/>
                                </mul>
                              </sub>
                            </sin>
                          </div>
                        </sin>
                      </cos>
                      <time/>
                    </sub>
                  </sub>
                </cos>
              </cos>
              <pi/>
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
