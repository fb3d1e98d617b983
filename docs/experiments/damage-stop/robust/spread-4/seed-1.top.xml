<population size="6">
  <genotype version="1" fitness="147.5009737143662" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <div>
            <const value="0.602708210865968"/>
            <const value="1.1779305129296544"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <div>
            <add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <sub>
                        <time/>
                        <time/>
                      </sub>
                      <sin>
                        <time/>
                      </sin>
                    </add>
                    <sub>
                      <add>
                        <const value="1.6644673168191522"/>
                        <segment/>
                      </add>
                      <sin>
                        <mul>
                          <adf/>
                          <pi/>
                        </mul>
                      </sin>
                    </sub>
                  </sub>
                </cos>
              </cos>
              <const value="1.3209380037964829"/>
            </add>
            <sub>
              <time/>
              <time/>
            </sub>
          </div>
          <mul>
            <adf/>
            <pi/>
          </mul>
        </sub>
        <cos>
          <cos>
            <sub>
              <add>
                <const value="1.6644673168191522"/>
                <segment/>
              </add>
              <sin>
                <sub>
                  <segment/>
                  <const value="1.3924319933403109"/>
                </sub>
              </sin>
            </sub>
          </cos>
        </cos>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="147.5009737143662" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <div>
            <const value="0.602708210865968"/>
            <const value="1.1779305129296544"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <div>
            <add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <adf/>
                      <const value="1.7718282759385762"/>
                    </add>
                    <sub>
                      <add>
                        <const value="1.6644673168191522"/>
                        <segment/>
                      </add>
                      <sin>
                        <mul>
                          <adf/>
                          <pi/>
                        </mul>
                      </sin>
                    </sub>
                  </sub>
                </cos>
              </cos>
              <const value="1.3209380037964829"/>
            </add>
            <sub>
              <time/>
              <time/>
            </sub>
          </div>
          <mul>
            <adf/>
            <pi/>
          </mul>
        </sub>
        <cos>
          <cos>
            <sub>
              <add>
                <const value="1.6644673168191522"/>
                <segment/>
              </add>
              <sin>
                <sub>
                  <segment/>
                  <const value="1.3924319933403109"/>
                </sub>
              </sin>
            </sub>
          </cos>
        </cos>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="147.5009737143662" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <div>
            <const value="0.602708210865968"/>
            <const value="1.1779305129296544"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <div>
            <add>
              <const value="1.289980508363927"/>
              <const value="1.3209380037964829"/>
            </add>
            <sub>
              <time/>
              <time/>
            </sub>
          </div>
          <mul>
            <adf/>
            <pi/>
          </mul>
        </sub>
        <cos>
          <cos>
            <sub>
              <add>
                <const value="1.6644673168191522"/>
                <segment/>
              </add>
              <sin>
                <sub>
                  <segment/>
                  <const value="1.3924319933403109"/>
                </sub>
              </sin>
            </sub>
          </cos>
        </cos>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="147.5009737143662" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <div>
            <const value="0.602708210865968"/>
            <const value="1.1779305129296544"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <div>
            <add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <adf/>
                      <const value="1.7718282759385762"/>
                    </add>
                    <sub>
                      <add>
                        <const value="1.6644673168191522"/>
                        <segment/>
                      </add>
                      <sin>
                        <mul>
                          <adf/>
                          <sub>
                            <cos>
                              <sub>
                                <cos>
                                  <segment/>
                                </cos>
                                <div>
                                  <mul>
                                    <const value="0.5218730105073497"/>
                                    <div>
                                      <time/>
                                      <pi/>
                                    </div>
                                  </mul>
                                  <sub>
                                    <time/>
                                    <adf/>
                                  </sub>
                                </div>
                              </sub>
                            </cos>
                            <pi/>
                          </sub>
                        </mul>
                      </sin>
                    </sub>
                  </sub>
                </cos>
              </cos>
              <const value="1.3209380037964829"/>
            </add>
            <sub>
              <time/>
              <time/>
            </sub>
          </div>
          <mul>
            <adf/>
            <pi/>
          </mul>
        </sub>
        <cos>
          <cos>
            <sub>
              <add>
                <const value="1.6644673168191522"/>
                <segment/>
              </add>
              <sin>
                <sub>
                  <segment/>
                  <const value="1.3924319933403109"/>
                </sub>
              </sin>
            </sub>
          </cos>
        </cos>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="147.5009737143662" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <div>
            <const value="0.602708210865968"/>
            <const value="1.1779305129296544"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <div>
            <add>
              <const value="1.289980508363927"/>
              <div>
                <pi/>
                <add>
                  <adf/>
                  <time/>
                </add>
              </div>
            </add>
            <sub>
              <time/>
              <time/>
            </sub>
          </div>
          <mul>
            <adf/>
            <pi/>
          </mul>
        </sub>
        <cos>
          <cos>
            <sub>
              <add>
                <const value="1.6644673168191522"/>
                <segment/>
              </add>
              <sin>
                <sub>
                  <segment/>
                  <const value="1.3924319933403109"/>
                </sub>
              </sin>
            </sub>
          </cos>
        </cos>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="147.5009737143662" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
          <div>
            <const value="0.602708210865968"/>
            <const value="1.1779305129296544"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <div>
            <add>
              <cos>
                <const value="1.956453189365834"/>
              </cos>
              <const value="1.3209380037964829"/>
            </add>
            <sub>
              <time/>
              <time/>
            </sub>
          </div>
          <mul>
            <adf/>
            <pi/>
          </mul>
        </sub>
        <cos>
          <cos>
            <sub>
              <add>
                <const value="1.6644673168191522"/>
                <segment/>
              </add>
              <sin>
                <sub>
                  <segment/>
                  <const value="1.3924319933403109"/>
                </sub>
              </sin>
            </sub>
          </cos>
        </cos>
      </sub>
    </vertical>
  </genotype>
</population>
