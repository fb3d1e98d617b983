<genotype version="1" fitness="130.31127468605615" generation="26" gait="sidewinding" sidewinding_index="0.9306">
  <horizontal>
    <cos>
      <sub>
        <add>
          <time/>
          <add>
            <segment/>
            <time/>
          </add>
        </add>
        <sub>
          <sub>
            <sub>
              <cos>
                <const value="1.1961570131872994"/>
              </cos>
              <time/>
            </sub>
            <time/>
          </sub>
          <time/>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <cos>
          <sin>
            <const value="0.8210362094344625"/>
          </sin>
        </cos>
        <div>
          <add>
            <cos>
              <sub>
                <cos>
                  <cos>
                    <const value="0.9860013139351762"/>
                  </cos>
                </cos>
                <div>
                  <add>
                    <div>
                      <segment/>
                      <pi/>
                    </div>
                    <sub>
                      <div>
                        <const value="1.604363119658995"/>
                        <const value="0.8210362094344625"/>
                      </div>
                      <cos>
                        <const value="0.9860013139351762"/>
                      </cos>
                    </sub>
                  </add>
                  <add>
                    <add>
                      <sin>
                        <sin>
                          <time/>
                        </sin>
                      </sin>
                      <sub>
                        <pi/>
                        <segment/>
                      </sub>
                    </add>
                    <segment/>
                  </add>
                </div>
              </sub>
            </cos>
            <sub>
              <div>
                <const value="1.4159596372639005"/>
                <const value="0.8210362094344625"/>
              </div>
              <cos>
                <const value="1.3209380037964829"/>
              </cos>
            </sub>
          </add>
          <adf/>
        </div>
      </mul>
      <sub>
        <cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8338895030177347"/>
            </div>
            <cos>
              <pi/>
            </cos>
          </sub>
        </cos>
        <div>
          <add>
            <adf/>
            <const value="0.8210362094344625"/>
          </add>
          <add>
            <add>
              <sin>
                <const value="0.09592059341197912"/>
              </sin>
              <sub>
                <cos>
                  <cos>
                    <time/>
                  </cos>
                </cos>
                <div>
                  <add>
                    <sin>
                      <const value="0.09592059341197912"/>
                    </sin>
                    <sub>
                      <pi/>
                      <segment/>
                    </sub>
                  </add>
                  <add>
                    <sin>
                      <segment/>
                    </sin>
                    <sub>
                      <pi/>
                      <segment/>
                    </sub>
                  </add>
                </div>
              </sub>
            </add>
            <segment/>
          </add>
        </div>
      </sub>
    </mul>
  </vertical>
</genotype>
