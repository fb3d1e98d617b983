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
                  <const value="1.5842742235135372"/>
                  <const value="1.9439121953533145"/>
                </mul>
              </cos>
            </sub>
            <cos>
              <const value="0.5151291376797171"/>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <time/>
          <const value="1.7284897790516849"/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.3168424679790638" range="1.074016779492796" threshold="0.10380932953120015"/>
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
                  <const value="1.5842742235135372"/>
                  <const value="1.9439121953533145"/>
                </mul>
              </cos>
            </sub>
            <cos>
              <mul>
                <const value="1.5842742235135372"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <pi/>
          <pi/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.3168424679790638" range="1.071522350347287" threshold="0.7667400134911498"/>
  </genotype>
  <genotype version="1" fitness="116.7020044187788">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <sub>
                  <mul>
                    <const value="0.14289189572144823"/>
                    <pi/>
                  </mul>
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
                  <const value="1.5842742235135372"/>
                  <const value="1.9439121953533145"/>
                </mul>
              </cos>
            </sub>
            <cos>
              <const value="0.5151291376797171"/>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <time/>
          <const value="1.7284897790516849"/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.3168424679790638" range="1.5898302711780616" threshold="0.10380932953120015"/>
  </genotype>
  <genotype version="1" fitness="116.7020044187788">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <sub>
                  <mul>
                    <const value="0.14289189572144823"/>
                    <pi/>
                  </mul>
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
                  <const value="1.5842742235135372"/>
                  <const value="1.9439121953533145"/>
                </mul>
              </cos>
            </sub>
            <cos>
              <const value="0.5151291376797171"/>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <time/>
          <const value="1.7284897790516849"/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.3168424679790638" range="1.494751005789012" threshold="0.2041897684262274"/>
  </genotype>
  <genotype version="1" fitness="116.7020044187788">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <sub>
                  <mul>
                    <const value="0.14289189572144823"/>
                    <pi/>
                  </mul>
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
                  <const value="1.5842742235135372"/>
                  <const value="1.9439121953533145"/>
                </mul>
              </cos>
            </sub>
            <cos>
              <const value="0.5151291376797171"/>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <time/>
          <const value="1.7284897790516849"/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.3168424679790638" range="1.074016779492796" threshold="0.10380932953120015"/>
  </genotype>
  <genotype version="1" fitness="116.7020044187788">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <sub>
                  <mul>
                    <const value="0.14289189572144823"/>
                    <pi/>
                  </mul>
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
                  <const value="1.5842742235135372"/>
                  <const value="1.9439121953533145"/>
                </mul>
              </cos>
            </sub>
            <cos>
              <const value="0.5151291376797171"/>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <time/>
          <const value="1.7284897790516849"/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-1.3168424679790638" range="1.074016779492796" threshold="0.2956918719136883"/>
  </genotype>
</population>
