<population size="6">
  <genotype version="1" fitness="178.1618664377039" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <time/>
          <sub>
            <time/>
            <sub>
              <cos>
                <const value="1.727450663787129"/>
              </cos>
              <div>
                <segment/>
                <const value="1.8161223255155075"/>
              </div>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="174.61354166975175" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <mul>
            <time/>
            <add>
              <const value="0.014685974600623819"/>
              <const value="1.308649238558744"/>
            </add>
          </mul>
          <sub>
            <time/>
            <sub>
              <sin>
                <cos>
                  <cos>
                    <add>
                      <time/>
                      <sub>
                        <sin>
                          <sub>
                            <time/>
                            <sub>
                              <const value="1.8161223255155075"/>
                              <sub>
                                <const value="0.705249965820568"/>
                                <const value="0.13335978413364757"/>
                              </sub>
                            </sub>
                          </sub>
                        </sin>
                        <div>
                          <segment/>
                          <const value="1.8161223255155075"/>
                        </div>
                      </sub>
                    </add>
                  </cos>
                </cos>
              </sin>
              <div>
                <segment/>
                <const value="1.8161223255155075"/>
              </div>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="174.28431244911812" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <time/>
          <sub>
            <time/>
            <sub>
              <cos>
                <const value="1.727450663787129"/>
              </cos>
              <div>
                <segment/>
                <const value="1.8161223255155075"/>
              </div>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="173.4849637788141" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <mul>
            <time/>
            <add>
              <const value="0.014685974600623819"/>
              <const value="1.308649238558744"/>
            </add>
          </mul>
          <sub>
            <time/>
            <sub>
              <sin>
                <cos>
                  <cos>
                    <add>
                      <time/>
                      <sub>
                        <sin>
                          <sub>
                            <time/>
                            <sub>
                              <const value="1.7974258113336024"/>
                              <sub>
                                <const value="0.705249965820568"/>
                                <const value="0.13335978413364757"/>
                              </sub>
                            </sub>
                          </sub>
                        </sin>
                        <div>
                          <segment/>
                          <const value="1.8161223255155075"/>
                        </div>
                      </sub>
                    </add>
                  </cos>
                </cos>
              </sin>
              <div>
                <segment/>
                <const value="1.8161223255155075"/>
              </div>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="173.26038140272973" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <mul>
            <time/>
            <add>
              <const value="0.03637982706728371"/>
              <const value="1.8161223255155075"/>
            </add>
          </mul>
          <sub>
            <time/>
            <sub>
              <time/>
              <sub>
                <time/>
                <sub>
                  <sin>
                    <sub>
                      <const value="0.705249965820568"/>
                      <const value="1.8161223255155075"/>
                    </sub>
                  </sin>
                  <div>
                    <segment/>
                    <const value="1.8161223255155075"/>
                  </div>
                </sub>
              </sub>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="172.44487481315574" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <time/>
          <sub>
            <time/>
            <sub>
              <sin>
                <cos>
                  <sub>
                    <pi/>
                    <const value="1.6251202286141708"/>
                  </sub>
                </cos>
              </sin>
              <div>
                <segment/>
                <const value="1.8161223255155075"/>
              </div>
            </sub>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
