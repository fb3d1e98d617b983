<genotype version="1" fitness="124.27388707522768" generation="79" gait="sidewinding" sidewinding_index="0.9888">
  <horizontal>
    <sin>
      <mul>
        <sub>
          <sin>
            <mul>
              <sub>
                <sin>
                  <mul>
                    <sub>
                      <sin>
                        <div>
                          <const value="0.3877179597674367"/>
                          <const value="1.6184954291092264"/>
                        </div>
                      </sin>
                      <add>
                        <pi/>
                        <segment/>
                      </add>
                    </sub>
                    <sin>
                      <sub>
                        <sin>
                          <pi/>
                        </sin>
                        <add>
                          <pi/>
                          <segment/>
                        </add>
                      </sub>
                    </sin>
                  </mul>
                </sin>
                <add>
                  <const value="1.4338242675049495"/>
                  <const value="1.6228421545443674"/>
                </add>
              </sub>
              <sin>
                <mul>
                  <sub>
                    <sin>
                      <sub>
                        <sin>
                          <time/>
                        </sin>
                        <add>
                          <pi/>
                          <segment/>
                        </add>
                      </sub>
                    </sin>
                    <add>
                      <const value="1.4338242675049495"/>
                      <const value="1.6228421545443674"/>
                    </add>
                  </sub>
                  <sin>
                    <sub>
                      <const value="1.898342941013601"/>
                      <time/>
                    </sub>
                  </sin>
                </mul>
              </sin>
            </mul>
          </sin>
          <add>
            <pi/>
            <segment/>
          </add>
        </sub>
        <sin>
          <sub>
            <const value="0.2593866772145934"/>
            <time/>
          </sub>
        </sin>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <div>
        <adf/>
        <add>
          <const value="1.5146179750037319"/>
          <cos>
            <mul>
              <mul>
                <time/>
                <time/>
              </mul>
              <sub>
                <adf/>
                <adf/>
              </sub>
            </mul>
          </cos>
        </add>
      </div>
    </sin>
  </vertical>
</genotype>
