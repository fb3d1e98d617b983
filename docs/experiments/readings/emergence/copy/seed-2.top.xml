<population size="6">
  <genotype version="1" fitness="290.17106219271614" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <segment/>
              <const value="0.08075220312866827"/>
            </div>
            <const value="1.4697419532649978"/>
          </mul>
          <sub>
            <sin>
              <mul>
                <const value="0.9685692982877627"/>
                <pi/>
              </mul>
            </sin>
            <mul>
              <pi/>
              <mul>
                <add>
                  <const value="1.2388009053920834"/>
                  <const value="0.1887887441528271"/>
                </add>
                <time/>
              </mul>
            </mul>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <sin>
            <sub>
              <add>
                <pi/>
                <mul>
                  <adf/>
                  <segment/>
                </mul>
              </add>
              <sub>
                <div>
                  <const value="1.587422419383826"/>
                  <const value="1.5325397460107795"/>
                </div>
                <sub>
                  <div>
                    <const value="1.587422419383826"/>
                    <segment/>
                  </div>
                  <sub>
                    <const value="0.007899568676509539"/>
                    <pi/>
                  </sub>
                </sub>
              </sub>
            </sub>
          </sin>
        </cos>
        <sin>
          <adf/>
        </sin>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="286.7762461849856" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <segment/>
              <const value="0.08075220312866827"/>
            </div>
            <const value="1.4697419532649978"/>
          </mul>
          <sub>
            <sin>
              <pi/>
            </sin>
            <mul>
              <pi/>
              <mul>
                <add>
                  <const value="1.2388009053920834"/>
                  <const value="0.1887887441528271"/>
                </add>
                <time/>
              </mul>
            </mul>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <sin>
            <sub>
              <add>
                <pi/>
                <mul>
                  <adf/>
                  <segment/>
                </mul>
              </add>
              <sub>
                <div>
                  <const value="1.587422419383826"/>
                  <segment/>
                </div>
                <sub>
                  <const value="0.007899568676509539"/>
                  <adf/>
                </sub>
              </sub>
            </sub>
          </sin>
        </cos>
        <sin>
          <adf/>
        </sin>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="286.14713940569715" gait="tumbling">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <segment/>
              <const value="0.08075220312866827"/>
            </div>
            <sin>
              <cos>
                <sub>
                  <pi/>
                  <const value="0.9545237872651946"/>
                </sub>
              </cos>
            </sin>
          </mul>
          <sub>
            <sin>
              <div>
                <sub>
                  <const value="1.8662057719154252"/>
                  <pi/>
                </sub>
                <segment/>
              </div>
            </sin>
            <mul>
              <pi/>
              <mul>
                <add>
                  <const value="1.2388009053920834"/>
                  <const value="0.1887887441528271"/>
                </add>
                <time/>
              </mul>
            </mul>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <sin>
            <sub>
              <add>
                <cos>
                  <mul>
                    <segment/>
                    <div>
                      <adf/>
                      <sin>
                        <segment/>
                      </sin>
                    </div>
                  </mul>
                </cos>
                <mul>
                  <adf/>
                  <adf/>
                </mul>
              </add>
              <sub>
                <time/>
                <sub>
                  <const value="0.3521152059307511"/>
                  <adf/>
                </sub>
              </sub>
            </sub>
          </sin>
        </cos>
        <sin>
          <adf/>
        </sin>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="284.54105163110034" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <segment/>
              <const value="0.08075220312866827"/>
            </div>
            <const value="1.4697419532649978"/>
          </mul>
          <sub>
            <sin>
              <mul>
                <const value="1.1920348142333947"/>
                <pi/>
              </mul>
            </sin>
            <mul>
              <pi/>
              <mul>
                <add>
                  <const value="1.2388009053920834"/>
                  <const value="0.1887887441528271"/>
                </add>
                <time/>
              </mul>
            </mul>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <sin>
            <sub>
              <add>
                <time/>
                <mul>
                  <adf/>
                  <segment/>
                </mul>
              </add>
              <sub>
                <time/>
                <sub>
                  <pi/>
                  <adf/>
                </sub>
              </sub>
            </sub>
          </sin>
        </cos>
        <sin>
          <adf/>
        </sin>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="283.7238341429426" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <segment/>
              <const value="0.08075220312866827"/>
            </div>
            <const value="1.4697419532649978"/>
          </mul>
          <sub>
            <sin>
              <mul>
                <const value="0.9685692982877627"/>
                <pi/>
              </mul>
            </sin>
            <mul>
              <pi/>
              <mul>
                <add>
                  <const value="1.2388009053920834"/>
                  <const value="0.1887887441528271"/>
                </add>
                <time/>
              </mul>
            </mul>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <sin>
            <sub>
              <add>
                <pi/>
                <mul>
                  <adf/>
                  <segment/>
                </mul>
              </add>
              <sub>
                <div>
                  <const value="1.587422419383826"/>
                  <add>
                    <sub>
                      <pi/>
                      <segment/>
                    </sub>
                    <mul>
                      <pi/>
                      <div>
                        <const value="0.8534844902774552"/>
                        <time/>
                      </div>
                    </mul>
                  </add>
                </div>
                <sub>
                  <div>
                    <const value="1.587422419383826"/>
                    <segment/>
                  </div>
                  <sub>
                    <const value="0.007899568676509539"/>
                    <pi/>
                  </sub>
                </sub>
              </sub>
            </sub>
          </sin>
        </cos>
        <sin>
          <adf/>
        </sin>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="281.2016421919074" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <sub>
              <segment/>
              <pi/>
            </sub>
            <sin>
              <cos>
                <sub>
                  <pi/>
                  <const value="0.9545237872651946"/>
                </sub>
              </cos>
            </sin>
          </mul>
          <sub>
            <sin>
              <div>
                <sub>
                  <const value="1.8662057719154252"/>
                  <pi/>
                </sub>
                <segment/>
              </div>
            </sin>
            <mul>
              <pi/>
              <mul>
                <add>
                  <const value="1.2388009053920834"/>
                  <const value="0.1887887441528271"/>
                </add>
                <time/>
              </mul>
            </mul>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <sin>
            <sub>
              <add>
                <cos>
                  <mul>
                    <segment/>
                    <div>
                      <adf/>
                      <sin>
                        <segment/>
                      </sin>
                    </div>
                  </mul>
                </cos>
                <mul>
                  <adf/>
                  <adf/>
                </mul>
              </add>
              <sub>
                <time/>
                <sub>
                  <const value="0.3521152059307511"/>
                  <adf/>
                </sub>
              </sub>
            </sub>
          </sin>
        </cos>
        <sin>
          <adf/>
        </sin>
      </mul>
    </vertical>
  </genotype>
</population>
