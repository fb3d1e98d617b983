<population size="6">
  <genotype version="1" fitness="230.2577389148853" gait="tumbling">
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
  <genotype version="1" fitness="223.71288879770017" gait="tumbling">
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
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="222.16605407019654" gait="tumbling">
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
                    <const value="1.7306323622997986"/>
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
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="222.1658598362795" gait="tumbling">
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
                    <const value="1.7306323622997986"/>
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
  <genotype version="1" fitness="212.6565552905105" gait="tumbling">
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
                    <const value="0.602708210865968"/>
                    <const value="1.1779305129296544"/>
                  </div>
                </sin>
              </div>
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
          <cos>
            <mul>
              <mul>
                <add>
                  <const value="0.01965601121232674"/>
                  <sin>
                    <div>
                      <pi/>
                      <const value="0.43007535306530875"/>
                    </div>
                  </sin>
                </add>
                <const value="0.35146086634053386"/>
              </mul>
              <pi/>
            </mul>
          </cos>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="205.42385124976195" gait="tumbling">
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
                      <cos>
                        <const value="1.3532737594188071"/>
                      </cos>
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
                    <const value="1.7306323622997986"/>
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
        <adf/>
      </sin>
    </vertical>
  </genotype>
</population>
