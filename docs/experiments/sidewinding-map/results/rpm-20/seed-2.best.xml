<genotype version="1" fitness="317.14311566406917" generation="79" gait="rolling" sidewinding_index="0.9981">
  <horizontal>
    <mul>
      <cos>
        <sub>
          <sub>
            <sub>
              <sub>
                <segment/>
                <time/>
              </sub>
              <sub>
                <const value="0.7652923508130591"/>
                <pi/>
              </sub>
            </sub>
            <time/>
          </sub>
          <sub>
            <time/>
            <pi/>
          </sub>
        </sub>
      </cos>
      <mul>
        <sin>
          <add>
            <add>
              <div>
                <time/>
                <const value="0.7078065803302411"/>
              </div>
              <div>
                <add>
                  <const value="0.5955444934309697"/>
                  <time/>
                </add>
                <const value="0.7078065803302411"/>
              </div>
            </add>
            <add>
              <add>
                <div>
                  <time/>
                  <const value="0.7078065803302411"/>
                </div>
                <div>
                  <time/>
                  <const value="0.7078065803302411"/>
                </div>
              </add>
              <add>
                <add>
                  <div>
                    <time/>
                    <const value="0.7078065803302411"/>
                  </div>
                  <div>
                    <time/>
                    <const value="0.7078065803302411"/>
                  </div>
                </add>
                <add>
                  <div>
                    <time/>
                    <const value="0.7078065803302411"/>
                  </div>
                  <div>
                    <time/>
                    <const value="0.7078065803302411"/>
                  </div>
                </add>
              </add>
            </add>
          </add>
        </sin>
        <sin>
          <div>
            <const value="0.20527271689529014"/>
            <const value="0.8327109488159687"/>
          </div>
        </sin>
      </mul>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <add>
        <pi/>
        <const value="1.0531290813773904"/>
      </add>
    </mul>
  </vertical>
</genotype>
