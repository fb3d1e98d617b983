<genotype version="1" fitness="254.15978868073705" generation="39" gait="tumbling" sidewinding_index="0.9949">
  <horizontal>
    <sin>
      <sin>
        <add>
          <div>
            <time/>
            <pi/>
          </div>
          <sub>
            <mul>
              <segment/>
              <const value="0.6390481355695297"/>
            </mul>
            <mul>
              <cos>
                <pi/>
              </cos>
              <add>
                <const value="0.176327292150948"/>
                <add>
                  <const value="0.176327292150948"/>
                  <add>
                    <const value="0.176327292150948"/>
                    <add>
                      <const value="0.176327292150948"/>
                      <add>
                        <const value="0.176327292150948"/>
                        <add>
                          <const value="0.176327292150948"/>
                          <add>
                            <mul>
                              <add>
                                <sin>
                                  <const value="0.6390481355695297"/>
                                </sin>
                                <time/>
                              </add>
                              <pi/>
                            </mul>
                            <time/>
                          </add>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </mul>
          </sub>
        </add>
      </sin>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <const value="1.979809802049605"/>
    </mul>
  </vertical>
</genotype>
