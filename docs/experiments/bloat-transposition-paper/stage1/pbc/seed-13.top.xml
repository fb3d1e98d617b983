<population size="6">
  <genotype version="1" fitness="108.74471983940607" gait="sidewinding">
    <horizontal>
      <div>
        <add>
          <mul>
            <time/>
            <const value="0.7061229088161289"/>
          </mul>
          <sub>
            <segment/>
            <const value="1.9151957543215585"/>
          </sub>
        </add>
        <sin>
          <sin>
            <add>
              <mul>
                <sub>
                  <time/>
                  <mul>
                    <const value="0.0319345362945318"/>
                    <pi/>
                  </mul>
                </sub>
                <pi/>
              </mul>
              <sub>
                <const value="0.668120200098987"/>
                <add>
                  <pi/>
                  <segment/>
                </add>
              </sub>
            </add>
          </sin>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <adf/>
          <time/>
        </add>
        <cos>
          <const value="1.7048288558889462"/>
        </cos>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="99.83735751192147" gait="sidewinding">
    <horizontal>
      <div>
        <add>
          <mul>
            <time/>
            <const value="0.7061229088161289"/>
          </mul>
          <sub>
            <time/>
            <segment/>
          </sub>
        </add>
        <sin>
          <sin>
            <add>
              <mul>
                <time/>
                <const value="1.7658416568380624"/>
              </mul>
              <sub>
                <time/>
                <segment/>
              </sub>
            </add>
          </sin>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <adf/>
          <sub>
            <div>
              <segment/>
              <adf/>
            </div>
            <const value="0.7560291695020755"/>
          </sub>
        </add>
        <mul>
          <add>
            <const value="0.939947307769109"/>
            <time/>
          </add>
          <sin>
            <cos>
              <const value="1.6405410540292147"/>
            </cos>
          </sin>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="99.67415342947459" gait="sidewinding">
    <horizontal>
      <div>
        <add>
          <mul>
            <time/>
            <const value="0.7061229088161289"/>
          </mul>
          <sub>
            <segment/>
            <const value="1.9151957543215585"/>
          </sub>
        </add>
        <sin>
          <sin>
            <add>
              <mul>
                <sub>
                  <time/>
                  <pi/>
                </sub>
                <pi/>
              </mul>
              <sub>
                <const value="0.668120200098987"/>
                <add>
                  <pi/>
                  <segment/>
                </add>
              </sub>
            </add>
          </sin>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <adf/>
          <time/>
        </add>
        <cos>
          <time/>
        </cos>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="99.51037859165928" gait="sidewinding">
    <horizontal>
      <div>
        <add>
          <mul>
            <time/>
            <const value="0.7061229088161289"/>
          </mul>
          <sub>
            <time/>
            <segment/>
          </sub>
        </add>
        <sin>
          <sin>
            <add>
              <mul>
                <time/>
                <const value="1.7658416568380624"/>
              </mul>
              <sub>
                <time/>
                <segment/>
              </sub>
            </add>
          </sin>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <adf/>
          <sub>
            <div>
              <segment/>
              <adf/>
            </div>
            <const value="0.34800650125052957"/>
          </sub>
        </add>
        <mul>
          <add>
            <const value="0.939947307769109"/>
            <time/>
          </add>
          <sin>
            <cos>
              <const value="1.6405410540292147"/>
            </cos>
          </sin>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="99.47568624043727" gait="sidewinding">
    <horizontal>
      <div>
        <add>
          <mul>
            <time/>
            <const value="0.7061229088161289"/>
          </mul>
          <sub>
            <segment/>
            <const value="1.9151957543215585"/>
          </sub>
        </add>
        <sin>
          <sin>
            <add>
              <mul>
                <sub>
                  <time/>
                  <pi/>
                </sub>
                <pi/>
              </mul>
              <sub>
                <const value="0.668120200098987"/>
                <add>
                  <pi/>
                  <segment/>
                </add>
              </sub>
            </add>
          </sin>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <adf/>
          <time/>
        </add>
        <cos>
          <div>
            <segment/>
            <time/>
          </div>
        </cos>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="99.46260707370607" gait="sidewinding">
    <horizontal>
      <div>
        <add>
          <mul>
            <time/>
            <const value="0.7061229088161289"/>
          </mul>
          <sub>
            <segment/>
            <const value="1.9151957543215585"/>
          </sub>
        </add>
        <sin>
          <sin>
            <add>
              <mul>
                <sub>
                  <time/>
                  <pi/>
                </sub>
                <pi/>
              </mul>
              <sub>
                <const value="0.668120200098987"/>
                <add>
                  <pi/>
                  <segment/>
                </add>
              </sub>
            </add>
          </sin>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <adf/>
          <time/>
        </add>
        <cos>
          <div>
            <segment/>
            <pi/>
          </div>
        </cos>
      </sub>
    </vertical>
  </genotype>
</population>
