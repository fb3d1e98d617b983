<genotype version="1" fitness="348.2364890218544" generation="60" gait="sidewinding" sidewinding_index="0.9939">
  <horizontal>
    <cos>
      <add>
        <sin>
          <const value="0.5458385327989621"/>
        </sin>
        <sub>
          <add>
            <segment/>
            <add>
              <sin>
                <pi/>
              </sin>
              <mul>
                <sub>
                  <const value="0.18162298384019637"/>
                  <const value="1.6280778527777504"/>
                </sub>
                <add>
                  <sin>
                    <pi/>
                  </sin>
                  <sub>
                    <add>
                      <segment/>
                      <add>
                        <sin>
                          <const value="0.5458385327989621"/>
                        </sin>
                        <mul>
                          <sub>
                            <const value="0.18162298384019637"/>
                            <const value="1.6280778527777504"/>
                          </sub>
                          <add>
                            <time/>
                            <time/>
                          </add>
                        </mul>
                      </add>
                    </add>
                    <add>
                      <time/>
                      <time/>
                    </add>
                  </sub>
                </add>
              </mul>
            </add>
          </add>
          <add>
            <time/>
            <time/>
          </add>
        </sub>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <mul>
        <adf/>
        <cos>
          <const value="0.3399837225177931"/>
        </cos>
      </mul>
      <mul>
        <const value="0.8671296653595564"/>
        <pi/>
      </mul>
    </div>
  </vertical>
</genotype>
