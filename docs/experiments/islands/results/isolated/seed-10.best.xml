<genotype version="1" fitness="178.45635484479942" generation="54" gait="rolling" sidewinding_index="0.9903">
  <horizontal>
    <cos>
      <sub>
        <add>
          <div>
            <const value="1.6056218934340243"/>
            <const value="1.0528221620628486"/>
          </div>
          <sub>
            <add>
              <mul>
                <time/>
                <const value="0.7200483621553082"/>
              </mul>
              <sub>
                <segment/>
                <time/>
              </sub>
            </add>
            <mul>
              <time/>
              <const value="1.9060764116697275"/>
            </mul>
          </sub>
        </add>
        <time/>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <add>
      <sin>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </sin>
      <sub>
        <div>
          <sin>
            <segment/>
          </sin>
          <mul>
            <div>
              <const value="0.0014208334268639433"/>
              <const value="0.4890308569212043"/>
            </div>
            <cos>
              <const value="1.1514696427714013"/>
            </cos>
          </mul>
        </div>
        <add>
          <mul>
            <cos>
              <mul>
                <time/>
                <pi/>
              </mul>
            </cos>
            <add>
              <mul>
                <cos>
                  <const value="1.1514696427714013"/>
                </cos>
                <add>
                  <mul>
                    <cos>
                      <adf/>
                    </cos>
                    <add>
                      <const value="0.023823015188360497"/>
                      <sin>
                        <sub>
                          <time/>
                          <cos>
                            <segment/>
                          </cos>
                        </sub>
                      </sin>
                    </add>
                  </mul>
                  <cos>
                    <add>
                      <segment/>
                      <pi/>
                    </add>
                  </cos>
                </add>
              </mul>
              <cos>
                <add>
                  <segment/>
                  <pi/>
                </add>
              </cos>
            </add>
          </mul>
          <cos>
            <add>
              <mul>
                <cos>
                  <adf/>
                </cos>
                <add>
                  <const value="0.023823015188360497"/>
                  <segment/>
                </add>
              </mul>
              <cos>
                <const value="1.1514696427714013"/>
              </cos>
            </add>
          </cos>
        </add>
      </sub>
    </add>
  </vertical>
</genotype>
