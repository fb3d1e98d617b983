<population size="6">
  <genotype version="1" fitness="168.68763395362035" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="1.3532737594188071"/>
            <segment/>
          </sub>
          <mul>
            <mul>
              <pi/>
              <time/>
            </mul>
            <mul>
              <const value="1.702773029196945"/>
              <const value="0.8806874296636782"/>
            </mul>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <add>
            <pi/>
            <const value="0.6308327458021319"/>
          </add>
          <adf/>
        </mul>
        <sin>
          <const value="0.25735067415072943"/>
        </sin>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="168.3779657233715" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="1.3532737594188071"/>
            <segment/>
          </sub>
          <mul>
            <mul>
              <pi/>
              <time/>
            </mul>
            <mul>
              <const value="1.702773029196945"/>
              <const value="0.8806874296636782"/>
            </mul>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <cos>
          <pi/>
        </cos>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="168.24652561315588" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="1.1588303276305174"/>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="167.63052219000988" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="1.3532737594188071"/>
            <segment/>
          </sub>
          <mul>
            <mul>
              <pi/>
              <time/>
            </mul>
            <mul>
              <const value="1.702773029196945"/>
              <const value="0.8806874296636782"/>
            </mul>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <mul>
            <adf/>
            <const value="0.900516692151706"/>
          </mul>
          <sub>
            <add>
              <time/>
              <add>
                <time/>
                <time/>
              </add>
            </add>
            <sin>
              <sub>
                <add>
                  <sin>
                    <add>
                      <adf/>
                      <sub>
                        <pi/>
                        <sub>
                          <time/>
                          <cos>
                            <const value="0.1803816918861585"/>
                          </cos>
                        </sub>
                      </sub>
                    </add>
                  </sin>
                  <segment/>
                </add>
                <div>
                  <const value="0.9225920061787798"/>
                  <adf/>
                </div>
              </sub>
            </sin>
          </sub>
        </mul>
        <sin>
          <add>
            <adf/>
            <sub>
              <time/>
              <sub>
                <time/>
                <cos>
                  <time/>
                </cos>
              </sub>
            </sub>
          </add>
        </sin>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="167.42997183113175" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <mul>
            <sin>
              <const value="0.7044032354374163"/>
            </sin>
            <pi/>
          </mul>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="164.57015312901447" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="1.8363457217964256"/>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <cos>
          <pi/>
        </cos>
      </mul>
    </vertical>
  </genotype>
</population>
