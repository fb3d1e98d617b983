<population size="6">
  <genotype version="1" fitness="258.8290745401227" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <segment/>
          <div>
            <add>
              <mul>
                <mul>
                  <cos>
                    <sub>
                      <const value="0.5254163523526025"/>
                      <pi/>
                    </sub>
                  </cos>
                  <time/>
                </mul>
                <const value="0.40841161850333485"/>
              </mul>
              <segment/>
            </add>
            <const value="0.09074069641461668"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="257.45522774364207" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <sub>
            <segment/>
            <time/>
          </sub>
          <div>
            <add>
              <mul>
                <mul>
                  <cos>
                    <sub>
                      <pi/>
                      <const value="1.1183417391175776"/>
                    </sub>
                  </cos>
                  <time/>
                </mul>
                <const value="0.40841161850333485"/>
              </mul>
              <segment/>
            </add>
            <const value="0.09074069641461668"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="237.4481423886499" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <sub>
            <segment/>
            <time/>
          </sub>
          <div>
            <add>
              <mul>
                <mul>
                  <cos>
                    <sub>
                      <const value="0.5254163523526025"/>
                      <div>
                        <sin>
                          <pi/>
                        </sin>
                        <mul>
                          <time/>
                          <div>
                            <add>
                              <mul>
                                <cos>
                                  <pi/>
                                </cos>
                                <time/>
                              </mul>
                              <segment/>
                            </add>
                            <const value="0.09074069641461668"/>
                          </div>
                        </mul>
                      </div>
                    </sub>
                  </cos>
                  <time/>
                </mul>
                <const value="0.40841161850333485"/>
              </mul>
              <segment/>
            </add>
            <const value="0.09074069641461668"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <add>
        <pi/>
        <sub>
          <adf/>
          <pi/>
        </sub>
      </add>
    </vertical>
  </genotype>
  <genotype version="1" fitness="233.15269753453947" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <sub>
            <segment/>
            <time/>
          </sub>
          <div>
            <add>
              <mul>
                <mul>
                  <cos>
                    <sub>
                      <const value="0.5254163523526025"/>
                      <div>
                        <sin>
                          <pi/>
                        </sin>
                        <mul>
                          <time/>
                          <div>
                            <sin>
                              <const value="0.2416369174493307"/>
                            </sin>
                            <const value="0.5274066995455031"/>
                          </div>
                        </mul>
                      </div>
                    </sub>
                  </cos>
                  <time/>
                </mul>
                <const value="0.40841161850333485"/>
              </mul>
              <segment/>
            </add>
            <const value="0.09074069641461668"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="232.68296490145872" gait="sidewinding">
    <horizontal>
      <sin>
        <sin>
          <sub>
            <mul>
              <add>
                <sub>
                  <segment/>
                  <const value="1.6627843470242993"/>
                </sub>
                <sub>
                  <const value="0.027229974532792633"/>
                  <div>
                    <pi/>
                    <cos>
                      <pi/>
                    </cos>
                  </div>
                </sub>
              </add>
              <const value="1.6627843470242993"/>
            </mul>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <segment/>
            </add>
          </sub>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <const value="1.5344211916766257"/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="232.36536807146953" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <sub>
            <segment/>
            <time/>
          </sub>
          <div>
            <add>
              <mul>
                <mul>
                  <cos>
                    <sub>
                      <const value="0.5254163523526025"/>
                      <div>
                        <sin>
                          <pi/>
                        </sin>
                        <mul>
                          <time/>
                          <div>
                            <sin>
                              <const value="0.2416369174493307"/>
                            </sin>
                            <const value="0.5274066995455031"/>
                          </div>
                        </mul>
                      </div>
                    </sub>
                  </cos>
                  <time/>
                </mul>
                <const value="0.5254163523526025"/>
              </mul>
              <segment/>
            </add>
            <const value="0.09074069641461668"/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
