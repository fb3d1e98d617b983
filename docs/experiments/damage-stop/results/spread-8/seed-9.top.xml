<population size="6">
  <genotype version="1" fitness="103.8409394611703" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <time/>
              <cos>
                <const value="1.8885057590526744"/>
              </cos>
            </div>
            <sub>
              <time/>
              <const value="0.3353416831152827"/>
            </sub>
          </sub>
          <div>
            <segment/>
            <mul>
              <add>
                <const value="0.7055498818351327"/>
                <pi/>
              </add>
              <add>
                <pi/>
                <const value="1.288995346994306"/>
              </add>
            </mul>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <div>
            <add>
              <cos>
                <sub>
                  <cos>
                    <segment/>
                  </cos>
                  <div>
                    <add>
                      <adf/>
                      <const value="1.0013684946431638"/>
                    </add>
                    <add>
                      <const value="0.22681932472160815"/>
                      <pi/>
                    </add>
                  </div>
                </sub>
              </cos>
              <sub>
                <const value="1.0681027340054126"/>
                <const value="1.3209380037964829"/>
              </sub>
            </add>
            <adf/>
          </div>
        </mul>
        <const value="1.5994142628126122"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="103.27472699858231" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <time/>
              <cos>
                <const value="1.8885057590526744"/>
              </cos>
            </div>
            <sub>
              <time/>
              <const value="0.3353416831152827"/>
            </sub>
          </sub>
          <div>
            <segment/>
            <mul>
              <add>
                <const value="0.7055498818351327"/>
                <add>
                  <const value="1.628711358643946"/>
                  <mul>
                    <pi/>
                    <const value="0.23199145689136813"/>
                  </mul>
                </add>
              </add>
              <add>
                <pi/>
                <const value="1.288995346994306"/>
              </add>
            </mul>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <adf/>
          </cos>
          <div>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
            <adf/>
          </div>
        </mul>
        <const value="1.5994142628126122"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="102.61801554146778" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <time/>
              <cos>
                <const value="1.8885057590526744"/>
              </cos>
            </div>
            <sub>
              <time/>
              <const value="0.3353416831152827"/>
            </sub>
          </sub>
          <div>
            <segment/>
            <mul>
              <add>
                <const value="0.7055498818351327"/>
                <add>
                  <const value="1.628711358643946"/>
                  <mul>
                    <pi/>
                    <const value="0.23199145689136813"/>
                  </mul>
                </add>
              </add>
              <add>
                <pi/>
                <const value="1.288995346994306"/>
              </add>
            </mul>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <sub>
            <segment/>
            <adf/>
          </sub>
          <div>
            <pi/>
            <adf/>
          </div>
        </mul>
        <const value="1.5994142628126122"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="101.30986591118256" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <time/>
              <cos>
                <const value="1.8885057590526744"/>
              </cos>
            </div>
            <sub>
              <time/>
              <const value="0.3353416831152827"/>
            </sub>
          </sub>
          <div>
            <segment/>
            <mul>
              <add>
                <const value="0.7055498818351327"/>
                <pi/>
              </add>
              <add>
                <pi/>
                <const value="1.288995346994306"/>
              </add>
            </mul>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <div>
            <add>
              <cos>
                <sub>
                  <cos>
                    <sub>
                      <cos>
                        <const value="0.6996748235890424"/>
                      </cos>
                      <segment/>
                    </sub>
                  </cos>
                  <div>
                    <add>
                      <adf/>
                      <const value="1.0013684946431638"/>
                    </add>
                    <add>
                      <const value="0.22681932472160815"/>
                      <pi/>
                    </add>
                  </div>
                </sub>
              </cos>
              <sub>
                <const value="1.0681027340054126"/>
                <const value="1.3209380037964829"/>
              </sub>
            </add>
            <adf/>
          </div>
        </mul>
        <const value="1.5994142628126122"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="100.39436411216208" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <time/>
              <cos>
                <const value="1.8885057590526744"/>
              </cos>
            </div>
            <sub>
              <time/>
              <const value="0.3353416831152827"/>
            </sub>
          </sub>
          <div>
            <segment/>
            <mul>
              <add>
                <const value="0.7055498818351327"/>
                <pi/>
              </add>
              <add>
                <pi/>
                <const value="0.3353416831152827"/>
              </add>
            </mul>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <div>
            <add>
              <time/>
              <segment/>
            </add>
            <adf/>
          </div>
        </mul>
        <const value="1.5994142628126122"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="99.66554976229698" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <time/>
              <cos>
                <const value="1.8885057590526744"/>
              </cos>
            </div>
            <sub>
              <time/>
              <const value="0.3353416831152827"/>
            </sub>
          </sub>
          <div>
            <segment/>
            <mul>
              <add>
                <const value="0.7055498818351327"/>
                <add>
                  <const value="1.628711358643946"/>
                  <mul>
                    <pi/>
                    <const value="0.23199145689136813"/>
                  </mul>
                </add>
              </add>
              <add>
                <pi/>
                <const value="1.288995346994306"/>
              </add>
            </mul>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <div>
            <pi/>
            <adf/>
          </div>
        </mul>
        <const value="1.5994142628126122"/>
      </mul>
    </vertical>
  </genotype>
</population>
