<population size="6">
  <genotype version="1" fitness="146.03660498975222" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <add>
                  <pi/>
                  <const value="0.8598244837080347"/>
                </add>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <const value="0.43356786281993176"/>
                      <add>
                        <mul>
                          <pi/>
                          <const value="1.9582051815939188"/>
                        </mul>
                        <add>
                          <const value="1.3672247232404586"/>
                          <segment/>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <cos>
              <const value="0.6243693716398335"/>
            </cos>
            <add>
              <div>
                <cos>
                  <time/>
                </cos>
                <sub>
                  <pi/>
                  <pi/>
                </sub>
              </div>
              <add>
                <sin>
                  <time/>
                </sin>
                <sin>
                  <const value="0.30519564470764426"/>
                </sin>
              </add>
            </add>
          </add>
          <mul>
            <pi/>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="144.79506538295877" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <add>
                  <pi/>
                  <const value="0.8598244837080347"/>
                </add>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <const value="0.43356786281993176"/>
                      <add>
                        <mul>
                          <pi/>
                          <const value="1.9582051815939188"/>
                        </mul>
                        <add>
                          <const value="1.3672247232404586"/>
                          <segment/>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <cos>
              <const value="0.6243693716398335"/>
            </cos>
            <add>
              <cos>
                <const value="0.6243693716398335"/>
              </cos>
              <add>
                <sin>
                  <time/>
                </sin>
                <sin>
                  <const value="0.30519564470764426"/>
                </sin>
              </add>
            </add>
          </add>
          <mul>
            <pi/>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="144.56286489800914" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <add>
                  <pi/>
                  <const value="0.8598244837080347"/>
                </add>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <const value="0.43356786281993176"/>
                      <add>
                        <mul>
                          <pi/>
                          <const value="1.9582051815939188"/>
                        </mul>
                        <add>
                          <const value="1.3672247232404586"/>
                          <segment/>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <cos>
              <add>
                <cos>
                  <const value="0.8929114606545174"/>
                </cos>
                <time/>
              </add>
            </cos>
            <add>
              <adf/>
              <pi/>
            </add>
          </add>
          <mul>
            <pi/>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="143.87850166384445" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <add>
                  <pi/>
                  <const value="0.8598244837080347"/>
                </add>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <const value="0.43356786281993176"/>
                      <add>
                        <mul>
                          <pi/>
                          <const value="1.9582051815939188"/>
                        </mul>
                        <add>
                          <const value="1.3672247232404586"/>
                          <segment/>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <adf/>
            <pi/>
          </add>
          <mul>
            <pi/>
            <const value="1.8399068597408592"/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="143.53869859629683" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <add>
                  <pi/>
                  <const value="0.8598244837080347"/>
                </add>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <const value="0.43356786281993176"/>
                      <add>
                        <mul>
                          <pi/>
                          <const value="1.9582051815939188"/>
                        </mul>
                        <add>
                          <const value="1.3672247232404586"/>
                          <segment/>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <cos>
              <cos>
                <const value="0.6243693716398335"/>
              </cos>
            </cos>
            <add>
              <div>
                <cos>
                  <time/>
                </cos>
                <sub>
                  <pi/>
                  <pi/>
                </sub>
              </div>
              <add>
                <sin>
                  <time/>
                </sin>
                <sin>
                  <const value="0.30519564470764426"/>
                </sin>
              </add>
            </add>
          </add>
          <mul>
            <pi/>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="143.44210982441817" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <add>
                  <pi/>
                  <const value="0.8598244837080347"/>
                </add>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <const value="0.43356786281993176"/>
                      <add>
                        <mul>
                          <pi/>
                          <const value="1.9582051815939188"/>
                        </mul>
                        <add>
                          <const value="1.3672247232404586"/>
                          <segment/>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <add>
            <adf/>
            <pi/>
          </add>
          <mul>
            <pi/>
            <pi/>
          </mul>
        </add>
      </mul>
    </vertical>
  </genotype>
</population>
