<genotype version="1" fitness="151.63990637023602" generation="27" gait="sidewinding" sidewinding_index="0.9799">
  <horizontal>
    <add>
      <mul>
        <sub>
          <pi/>
          <pi/>
        </sub>
        <div>
          <cos>
            <add>
              <mul>
                <pi/>
                <const value="1.9582051815939188"/>
              </mul>
              <add>
                <mul>
                  <pi/>
                  <const value="1.9582051815939188"/>
                </mul>
                <time/>
              </add>
            </add>
          </cos>
          <pi/>
        </div>
      </mul>
      <sin>
        <add>
          <mul>
            <sub>
              <pi/>
              <pi/>
            </sub>
            <sub>
              <sin>
                <add>
                  <mul>
                    <sub>
                      <time/>
                      <const value="1.4178482958819878"/>
                    </sub>
                    <pi/>
                  </mul>
                  <time/>
                </add>
              </sin>
              <pi/>
            </sub>
          </mul>
          <sin>
            <add>
              <mul>
                <mul>
                  <pi/>
                  <const value="1.9582051815939188"/>
                </mul>
                <add>
                  <time/>
                  <pi/>
                </add>
              </mul>
              <sub>
                <div>
                  <const value="1.4370166595814393"/>
                  <add>
                    <const value="0.6992518511643129"/>
                    <segment/>
                  </add>
                </div>
                <sub>
                  <time/>
                  <segment/>
                </sub>
              </sub>
            </add>
          </sin>
        </add>
      </sin>
    </add>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <div>
          <adf/>
          <cos>
            <const value="1.1882908362246682"/>
          </cos>
        </div>
        <mul>
          <const value="1.1882908362246682"/>
          <pi/>
        </mul>
      </sub>
    </sin>
  </vertical>
</genotype>
