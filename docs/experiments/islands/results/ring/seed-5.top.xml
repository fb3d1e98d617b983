<population size="6">
  <genotype version="1" fitness="278.86380480311533" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <add>
            <add>
              <mul>
                <const value="0.3319019467268758"/>
                <segment/>
              </mul>
              <add>
                <add>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <mul>
                    <const value="1.7778800412895053"/>
                    <time/>
                  </mul>
                </add>
                <mul>
                  <div>
                    <div>
                      <const value="1.0029852059001683"/>
                      <segment/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7803410414250724"/>
                    </div>
                  </div>
                  <sub>
                    <const value="1.0029852059001683"/>
                    <segment/>
                  </sub>
                </mul>
              </add>
            </add>
            <mul>
              <const value="1.610216009338698"/>
              <time/>
            </mul>
          </add>
          <mul>
            <div>
              <segment/>
              <mul>
                <add>
                  <segment/>
                  <segment/>
                </add>
                <sin>
                  <const value="0.765359691877658"/>
                </sin>
              </mul>
            </div>
            <sub>
              <sub>
                <const value="0.9867457562695023"/>
                <segment/>
              </sub>
              <sin>
                <const value="1.6777652902453484"/>
              </sin>
            </sub>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.4349641125923749"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="270.4719951522865" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <add>
            <add>
              <mul>
                <const value="0.3319019467268758"/>
                <segment/>
              </mul>
              <add>
                <add>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <mul>
                    <const value="1.7778800412895053"/>
                    <time/>
                  </mul>
                </add>
                <mul>
                  <div>
                    <div>
                      <const value="1.0029852059001683"/>
                      <segment/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7803410414250724"/>
                    </div>
                  </div>
                  <sub>
                    <const value="1.0029852059001683"/>
                    <segment/>
                  </sub>
                </mul>
              </add>
            </add>
            <mul>
              <const value="1.610216009338698"/>
              <time/>
            </mul>
          </add>
          <mul>
            <div>
              <segment/>
              <mul>
                <add>
                  <segment/>
                  <segment/>
                </add>
                <const value="0.8535757177713785"/>
              </mul>
            </div>
            <sub>
              <sub>
                <const value="0.9867457562695023"/>
                <segment/>
              </sub>
              <sin>
                <const value="1.6777652902453484"/>
              </sin>
            </sub>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.4349641125923749"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="270.4719951522865" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <add>
            <add>
              <mul>
                <const value="0.3319019467268758"/>
                <segment/>
              </mul>
              <add>
                <add>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <mul>
                    <const value="1.7778800412895053"/>
                    <time/>
                  </mul>
                </add>
                <mul>
                  <div>
                    <div>
                      <const value="1.0029852059001683"/>
                      <segment/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7803410414250724"/>
                    </div>
                  </div>
                  <sub>
                    <const value="1.0029852059001683"/>
                    <segment/>
                  </sub>
                </mul>
              </add>
            </add>
            <mul>
              <const value="1.610216009338698"/>
              <time/>
            </mul>
          </add>
          <mul>
            <div>
              <segment/>
              <mul>
                <add>
                  <segment/>
                  <segment/>
                </add>
                <const value="0.8535757177713785"/>
              </mul>
            </div>
            <sub>
              <sub>
                <const value="0.9867457562695023"/>
                <segment/>
              </sub>
              <sin>
                <const value="1.6777652902453484"/>
              </sin>
            </sub>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <const value="1.4349641125923749"/>
          <adf/>
        </mul>
        <sub>
          <pi/>
          <pi/>
        </sub>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="268.345105905529" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <add>
            <add>
              <mul>
                <const value="0.3319019467268758"/>
                <segment/>
              </mul>
              <add>
                <add>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <mul>
                    <const value="1.7778800412895053"/>
                    <time/>
                  </mul>
                </add>
                <mul>
                  <div>
                    <div>
                      <const value="1.0029852059001683"/>
                      <segment/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7803410414250724"/>
                    </div>
                  </div>
                  <sub>
                    <const value="1.0029852059001683"/>
                    <segment/>
                  </sub>
                </mul>
              </add>
            </add>
            <mul>
              <const value="1.610216009338698"/>
              <time/>
            </mul>
          </add>
          <mul>
            <div>
              <segment/>
              <mul>
                <add>
                  <segment/>
                  <segment/>
                </add>
                <const value="0.8535757177713785"/>
              </mul>
            </div>
            <sub>
              <sub>
                <const value="0.729882304369424"/>
                <segment/>
              </sub>
              <sin>
                <const value="0.8535757177713785"/>
              </sin>
            </sub>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.4349641125923749"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="268.144334603211" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <add>
            <add>
              <mul>
                <const value="0.3319019467268758"/>
                <segment/>
              </mul>
              <add>
                <add>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <mul>
                    <div>
                      <div>
                        <const value="1.0029852059001683"/>
                        <segment/>
                      </div>
                      <div>
                        <time/>
                        <const value="0.7803410414250724"/>
                      </div>
                    </div>
                    <sub>
                      <const value="0.9867457562695023"/>
                      <segment/>
                    </sub>
                  </mul>
                </add>
                <mul>
                  <const value="1.7778800412895053"/>
                  <time/>
                </mul>
              </add>
            </add>
            <mul>
              <const value="1.610216009338698"/>
              <time/>
            </mul>
          </add>
          <mul>
            <div>
              <segment/>
              <mul>
                <add>
                  <segment/>
                  <segment/>
                </add>
                <const value="0.8535757177713785"/>
              </mul>
            </div>
            <sub>
              <sub>
                <const value="0.9867457562695023"/>
                <segment/>
              </sub>
              <sin>
                <const value="1.6777652902453484"/>
              </sin>
            </sub>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.4349641125923749"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="266.948785221295" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <add>
            <add>
              <mul>
                <const value="0.3319019467268758"/>
                <segment/>
              </mul>
              <add>
                <add>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <mul>
                    <const value="1.7778800412895053"/>
                    <time/>
                  </mul>
                </add>
                <mul>
                  <div>
                    <div>
                      <const value="1.0029852059001683"/>
                      <segment/>
                    </div>
                    <div>
                      <time/>
                      <const value="0.7803410414250724"/>
                    </div>
                  </div>
                  <sub>
                    <const value="0.9867457562695023"/>
                    <segment/>
                  </sub>
                </mul>
              </add>
            </add>
            <mul>
              <const value="1.610216009338698"/>
              <time/>
            </mul>
          </add>
          <mul>
            <div>
              <segment/>
              <mul>
                <add>
                  <segment/>
                  <segment/>
                </add>
                <const value="0.8535757177713785"/>
              </mul>
            </div>
            <sub>
              <sub>
                <const value="0.9867457562695023"/>
                <segment/>
              </sub>
              <sin>
                <const value="1.7778800412895053"/>
              </sin>
            </sub>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.4349641125923749"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
