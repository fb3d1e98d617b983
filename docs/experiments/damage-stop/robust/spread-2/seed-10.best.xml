<genotype version="1" fitness="254.6869698292111" generation="28" gait="sidewinding" sidewinding_index="0.9868">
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
                  <const value="1.9581104448851177"/>
                  <time/>
                </mul>
                <mul>
                  <pi/>
                  <const value="0.11643924536126882"/>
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
                      <mul>
                        <add>
                          <sub>
                            <mul>
                              <pi/>
                              <segment/>
                            </mul>
                            <sub>
                              <const value="0.3331620434744329"/>
                              <const value="1.6585683558986561"/>
                            </sub>
                          </sub>
                          <sub>
                            <sub>
                              <div>
                                <segment/>
                                <const value="1.3353096873468608"/>
                              </div>
                              <sub>
                                <mul>
                                  <pi/>
                                  <segment/>
                                </mul>
                                <sub>
                                  <time/>
                                  <const value="1.3532737594188071"/>
                                </sub>
                              </sub>
                            </sub>
                            <sin>
                              <add>
                                <mul>
                                  <const value="1.9581104448851177"/>
                                  <time/>
                                </mul>
                                <mul>
                                  <pi/>
                                  <const value="0.11643924536126882"/>
                                </mul>
                              </add>
                            </sin>
                          </sub>
                        </add>
                        <const value="0.9603386614107483"/>
                      </mul>
                      <mul>
                        <time/>
                        <pi/>
                      </mul>
                    </add>
                    <time/>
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
