<genotype version="1" fitness="133.66142586014516" generation="40" gait="sidewinding" sidewinding_index="0.8736">
  <horizontal>
    <sin>
      <sub>
        <sub>
          <sub>
            <div>
              <sub>
                <pi/>
                <add>
                  <add>
                    <div>
                      <time/>
                      <const value="0.11285530692676415"/>
                    </div>
                    <time/>
                  </add>
                  <const value="1.319144745033523"/>
                </add>
              </sub>
              <div>
                <sub>
                  <div>
                    <segment/>
                    <time/>
                  </div>
                  <add>
                    <add>
                      <add>
                        <div>
                          <time/>
                          <const value="0.11285530692676415"/>
                        </div>
                        <time/>
                      </add>
                      <const value="1.319144745033523"/>
                    </add>
                    <const value="1.319144745033523"/>
                  </add>
                </sub>
                <div>
                  <mul>
                    <pi/>
                    <mul>
                      <time/>
                      <const value="1.0189025456968337"/>
                    </mul>
                  </mul>
                  <pi/>
                </div>
              </div>
            </div>
            <add>
              <segment/>
              <const value="1.9981572510337677"/>
            </add>
          </sub>
          <add>
            <time/>
            <const value="1.3977965106087162"/>
          </add>
        </sub>
        <div>
          <sub>
            <div>
              <add>
                <segment/>
                <const value="1.9981572510337677"/>
              </add>
              <mul>
                <cos>
                  <pi/>
                </cos>
                <sin>
                  <const value="1.1201716575233085"/>
                </sin>
              </mul>
            </div>
            <add>
              <add>
                <div>
                  <time/>
                  <const value="0.11285530692676415"/>
                </div>
                <time/>
              </add>
              <const value="1.319144745033523"/>
            </add>
          </sub>
          <div>
            <mul>
              <pi/>
              <mul>
                <const value="1.517632940861002"/>
                <sin>
                  <const value="0.5412440272455608"/>
                </sin>
              </mul>
            </mul>
            <pi/>
          </div>
        </div>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <pi/>
      <adf/>
    </div>
  </vertical>
</genotype>
