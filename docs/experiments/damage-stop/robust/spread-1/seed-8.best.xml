<genotype version="1" fitness="230.2577389148853" generation="23" gait="tumbling" sidewinding_index="0.8221">
  <horizontal>
    <cos>
      <mul>
        <sub>
          <add>
            <sub>
              <add>
                <time/>
                <add>
                  <segment/>
                  <time/>
                </add>
              </add>
              <mul>
                <mul>
                  <const value="0.5733234249649499"/>
                  <segment/>
                </mul>
                <cos>
                  <cos>
                    <pi/>
                  </cos>
                </cos>
              </mul>
            </sub>
            <div>
              <cos>
                <const value="1.1961570131872994"/>
              </cos>
              <sin>
                <div>
                  <const value="0.4411686425249508"/>
                  <const value="1.1779305129296544"/>
                </div>
              </sin>
            </div>
          </add>
          <sub>
            <sub>
              <sub>
                <cos>
                  <pi/>
                </cos>
                <time/>
              </sub>
              <time/>
            </sub>
            <time/>
          </sub>
        </sub>
        <cos>
          <mul>
            <add>
              <sin>
                <sub>
                  <const value="0.9733200657621031"/>
                  <const value="1.5403365520393244"/>
                </sub>
              </sin>
              <mul>
                <sin>
                  <const value="1.1283761534054606"/>
                </sin>
                <pi/>
              </mul>
            </add>
            <pi/>
          </mul>
        </cos>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <adf/>
        <pi/>
      </sub>
    </sin>
  </vertical>
</genotype>
