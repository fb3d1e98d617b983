<genotype version="1" fitness="255.73340081670574" generation="70" gait="sidewinding" sidewinding_index="0.9873">
  <horizontal>
    <sin>
      <add>
        <mul>
          <cos>
            <sin>
              <cos>
                <cos>
                  <const value="1.4831562827526594"/>
                </cos>
              </cos>
            </sin>
          </cos>
          <sub>
            <sub>
              <mul>
                <add>
                  <div>
                    <const value="0.12389767906443816"/>
                    <time/>
                  </div>
                  <sin>
                    <add>
                      <div>
                        <const value="0.12389767906443816"/>
                        <time/>
                      </div>
                      <pi/>
                    </add>
                  </sin>
                </add>
                <const value="1.0816099535911439"/>
              </mul>
              <sub>
                <segment/>
                <pi/>
              </sub>
            </sub>
            <cos>
              <pi/>
            </cos>
          </sub>
        </mul>
        <div>
          <cos>
            <mul>
              <cos>
                <pi/>
              </cos>
              <mul>
                <pi/>
                <sin>
                  <div>
                    <const value="0.20527271689529014"/>
                    <const value="0.8327109488159687"/>
                  </div>
                </sin>
              </mul>
            </mul>
          </cos>
          <sin>
            <add>
              <div>
                <const value="0.12389767906443816"/>
                <time/>
              </div>
              <pi/>
            </add>
          </sin>
        </div>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <time/>
      <adf/>
    </div>
  </vertical>
</genotype>
