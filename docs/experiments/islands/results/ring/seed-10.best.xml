<genotype version="1" fitness="195.66831076836232" generation="70" gait="rolling" sidewinding_index="0.9986">
  <horizontal>
    <cos>
      <sub>
        <add>
          <sub>
            <segment/>
            <time/>
          </sub>
          <sub>
            <const value="1.6056218934340243"/>
            <time/>
          </sub>
        </add>
        <mul>
          <time/>
          <const value="1.6056218934340243"/>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <add>
      <sin>
        <mul>
          <sub>
            <div>
              <sin>
                <sub>
                  <adf/>
                  <pi/>
                </sub>
              </sin>
              <mul>
                <sub>
                  <div>
                    <sin>
                      <sub>
                        <adf/>
                        <pi/>
                      </sub>
                    </sin>
                    <mul>
                      <div>
                        <const value="0.0014208334268639433"/>
                        <time/>
                      </div>
                      <cos>
                        <add>
                          <segment/>
                          <pi/>
                        </add>
                      </cos>
                    </mul>
                  </div>
                  <add>
                    <mul>
                      <div>
                        <const value="0.0014208334268639433"/>
                        <time/>
                      </div>
                      <cos>
                        <const value="1.1514696427714013"/>
                      </cos>
                    </mul>
                    <cos>
                      <add>
                        <const value="0.023823015188360497"/>
                        <segment/>
                      </add>
                    </cos>
                  </add>
                </sub>
                <mul>
                  <div>
                    <const value="0.0014208334268639433"/>
                    <time/>
                  </div>
                  <cos>
                    <const value="1.1514696427714013"/>
                  </cos>
                </mul>
              </mul>
            </div>
            <add>
              <mul>
                <div>
                  <sin>
                    <sub>
                      <adf/>
                      <pi/>
                    </sub>
                  </sin>
                  <mul>
                    <div>
                      <const value="0.0014208334268639433"/>
                      <time/>
                    </div>
                    <cos>
                      <adf/>
                    </cos>
                  </mul>
                </div>
                <pi/>
              </mul>
              <cos>
                <add>
                  <segment/>
                  <pi/>
                </add>
              </cos>
            </add>
          </sub>
          <mul>
            <div>
              <const value="0.0014208334268639433"/>
              <time/>
            </div>
            <cos>
              <const value="1.1514696427714013"/>
            </cos>
          </mul>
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
              <time/>
            </div>
            <cos>
              <const value="1.0922869091647491"/>
            </cos>
          </mul>
        </div>
        <add>
          <mul>
            <cos>
              <adf/>
            </cos>
            <add>
              <mul>
                <div>
                  <const value="0.0014208334268639433"/>
                  <time/>
                </div>
                <cos>
                  <const value="1.1514696427714013"/>
                </cos>
              </mul>
              <cos>
                <add>
                  <const value="0.023823015188360497"/>
                  <segment/>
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
      </sub>
    </add>
  </vertical>
</genotype>
