<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <sub>
                  <pi/>
                  <segment/>
                </sub>
                <sub>
                  <sub>
                    <segment/>
                    <mul>
                      <sub>
                        <segment/>
                        <time/>
                      </sub>
                      <add>
                        <pi/>
                        <pi/>
                      </add>
                    </mul>
                  </sub>
                  <segment/>
                </sub>
              </sub>
              <cos>
                <mul>
                  <const value="1.4996938619265334"/>
                  <const value="1.9439121953533145"/>
                </mul>
              </cos>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="0.6131528213810633"/>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.1363939691226248" range="0.5083897307673599" threshold="0.029455252652700003"/>
  </genotype>
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <sub>
                  <pi/>
                  <segment/>
                </sub>
                <sub>
                  <sub>
                    <segment/>
                    <mul>
                      <sub>
                        <segment/>
                        <time/>
                      </sub>
                      <add>
                        <pi/>
                        <pi/>
                      </add>
                    </mul>
                  </sub>
                  <segment/>
                </sub>
              </sub>
              <cos>
                <mul>
                  <const value="1.4996938619265334"/>
                  <const value="1.9439121953533145"/>
                </mul>
              </cos>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="0.6131528213810633"/>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.4144390861286624" range="0.5083897307673599" threshold="0.3150750824216548"/>
  </genotype>
  <genotype version="1" fitness="114.2440393273024">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
                <sub>
                  <segment/>
                  <mul>
                    <sub>
                      <segment/>
                      <time/>
                    </sub>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                  </mul>
                </sub>
                <segment/>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="0.6131528213810633"/>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.4144390861286624" range="0.5083897307673599" threshold="0.4380515431459557"/>
  </genotype>
  <genotype version="1" fitness="114.2440393273024">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
                <sub>
                  <segment/>
                  <mul>
                    <sub>
                      <segment/>
                      <time/>
                    </sub>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                  </mul>
                </sub>
                <segment/>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="0.6131528213810633"/>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.8730979925315351" range="0.5083897307673599" threshold="0.30302549051714456"/>
  </genotype>
  <genotype version="1" fitness="114.2440393273024">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
                <sub>
                  <segment/>
                  <mul>
                    <sub>
                      <segment/>
                      <time/>
                    </sub>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                  </mul>
                </sub>
                <segment/>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="0.6131528213810633"/>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.1363939691226248" range="0.5083897307673599" threshold="0.30302549051714456"/>
  </genotype>
  <genotype version="1" fitness="114.2440393273024">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
                <sub>
                  <segment/>
                  <mul>
                    <sub>
                      <segment/>
                      <time/>
                    </sub>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                  </mul>
                </sub>
                <segment/>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="0.6131528213810633"/>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.1363939691226248" range="0.4810953775291049" threshold="0.0938513732523115"/>
  </genotype>
</population>
