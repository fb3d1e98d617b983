<population size="6">
  <genotype version="1" fitness="254.6869698292111" gait="sidewinding">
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
  <genotype version="1" fitness="249.68109937684605" gait="sidewinding">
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
  <genotype version="1" fitness="248.693759699136" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <sub>
                <add>
                  <mul>
                    <const value="1.9581104448851177"/>
                    <time/>
                  </mul>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                </add>
                <time/>
              </sub>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <cos>
              <const value="1.4661089754538856"/>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <adf/>
          <const value="0.5865597836000342"/>
        </mul>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="247.67683167041017" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <sub>
                <add>
                  <mul>
                    <const value="1.9581104448851177"/>
                    <time/>
                  </mul>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                </add>
                <time/>
              </sub>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <cos>
              <cos>
                <sin>
                  <div>
                    <segment/>
                    <const value="1.782254574746251"/>
                  </div>
                </sin>
              </cos>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <adf/>
          <const value="0.5865597836000342"/>
        </mul>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="247.00774623410993" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <sub>
                <add>
                  <mul>
                    <const value="1.9581104448851177"/>
                    <time/>
                  </mul>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                </add>
                <time/>
              </sub>
              <div>
                <cos>
                  <div>
                    <time/>
                    <pi/>
                  </div>
                </cos>
                <pi/>
              </div>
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
                  <const value="1.758094917233516"/>
                  <sub>
                    <mul>
                      <const value="1.7009398893915513"/>
                      <time/>
                    </mul>
                    <mul>
                      <const value="1.2866575178690247"/>
                      <segment/>
                    </mul>
                  </sub>
                </sub>
              </cos>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <adf/>
          <const value="0.5865597836000342"/>
        </mul>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="246.22135921437118" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <sub>
                <add>
                  <mul>
                    <pi/>
                    <div>
                      <time/>
                      <const value="1.271994687468961"/>
                    </div>
                  </mul>
                  <mul>
                    <pi/>
                    <div>
                      <time/>
                      <const value="1.271994687468961"/>
                    </div>
                  </mul>
                </add>
                <time/>
              </sub>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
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
                        <time/>
                        <segment/>
                      </add>
                      <const value="0.9603386614107483"/>
                    </mul>
                    <mul>
                      <const value="0.7427194345546417"/>
                      <segment/>
                    </mul>
                  </add>
                  <time/>
                </sub>
              </cos>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <sin>
            <mul>
              <adf/>
              <const value="0.5865597836000342"/>
            </mul>
          </sin>
          <pi/>
        </sub>
      </sin>
    </vertical>
  </genotype>
</population>
