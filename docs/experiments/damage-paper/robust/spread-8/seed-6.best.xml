<genotype version="1" fitness="107.27719487111976" generation="24" gait="rolling" sidewinding_index="0.9992">
  <horizontal>
    <add>
      <mul>
        <sin>
          <pi/>
        </sin>
        <pi/>
      </mul>
      <sin>
        <mul>
          <cos>
            <const value="0.8878590428552087"/>
          </cos>
          <add>
            <pi/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <add>
                      <pi/>
                      <const value="1.595798316071711"/>
                    </add>
                    <add>
                      <time/>
                      <add>
                        <time/>
                        <add>
                          <const value="0.43356786281993176"/>
                          <add>
                            <time/>
                            <add>
                              <const value="0.8222670566925059"/>
                              <add>
                                <time/>
                                <add>
                                  <const value="0.8813613798453726"/>
                                  <sub>
                                    <const value="1.781431499212175"/>
                                    <pi/>
                                  </sub>
                                </add>
                              </add>
                            </add>
                          </add>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </sin>
    </add>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <div>
          <adf/>
          <pi/>
        </div>
        <mul>
          <pi/>
          <pi/>
        </mul>
      </sub>
    </sin>
  </vertical>
</genotype>
