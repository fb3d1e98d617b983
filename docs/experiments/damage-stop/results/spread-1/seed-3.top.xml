<population size="6">
  <genotype version="1" fitness="211.95109014688603" gait="tumbling">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <const value="0.8878590428552087"/>
          </cos>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <mul>
                        <segment/>
                        <const value="1.6764045018843998"/>
                      </mul>
                      <sub>
                        <const value="1.4166883060541893"/>
                        <segment/>
                      </sub>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="202.06970135244185" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <sub>
            <add>
              <time/>
              <add>
                <mul>
                  <pi/>
                  <mul>
                    <time/>
                    <const value="1.7996308579690568"/>
                  </mul>
                </mul>
                <const value="1.8884080919237678"/>
              </add>
            </add>
            <sub>
              <time/>
              <segment/>
            </sub>
          </sub>
          <cos>
            <const value="0.8878590428552087"/>
          </cos>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="196.28774532291575" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <sub>
            <add>
              <time/>
              <add>
                <mul>
                  <pi/>
                  <mul>
                    <time/>
                    <const value="1.7996308579690568"/>
                  </mul>
                </mul>
                <const value="1.92000915880141"/>
              </add>
            </add>
            <sub>
              <time/>
              <segment/>
            </sub>
          </sub>
          <cos>
            <const value="0.8878590428552087"/>
          </cos>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="195.28996238870027" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <const value="0.8878590428552087"/>
          </cos>
          <add>
            <time/>
            <add>
              <mul>
                <const value="1.9581104448851177"/>
                <time/>
              </mul>
              <sub>
                <sub>
                  <pi/>
                  <segment/>
                </sub>
                <div>
                  <time/>
                  <cos>
                    <const value="1.9581104448851177"/>
                  </cos>
                </div>
              </sub>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="194.29550974766786" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <const value="0.8878590428552087"/>
          </cos>
          <add>
            <sub>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <add>
                        <mul>
                          <time/>
                          <pi/>
                        </mul>
                        <sub>
                          <const value="1.4166883060541893"/>
                          <segment/>
                        </sub>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
              <mul>
                <time/>
                <const value="1.7996308579690568"/>
              </mul>
            </sub>
            <div>
              <cos>
                <mul>
                  <segment/>
                  <const value="1.6764045018843998"/>
                </mul>
              </cos>
              <pi/>
            </div>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="185.98958682069758" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <cos>
            <const value="0.8878590428552087"/>
          </cos>
          <add>
            <time/>
            <add>
              <sub>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <add>
                        <time/>
                        <add>
                          <time/>
                          <add>
                            <time/>
                            <segment/>
                          </add>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
                <mul>
                  <time/>
                  <const value="1.7996308579690568"/>
                </mul>
              </sub>
              <div>
                <cos>
                  <sub>
                    <sub>
                      <const value="1.3532737594188071"/>
                      <segment/>
                    </sub>
                    <div>
                      <time/>
                      <cos>
                        <add>
                          <div>
                            <segment/>
                            <time/>
                          </div>
                          <add>
                            <pi/>
                            <time/>
                          </add>
                        </add>
                      </cos>
                    </div>
                  </sub>
                </cos>
                <pi/>
              </div>
            </add>
          </add>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
