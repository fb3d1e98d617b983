<population size="6">
  <genotype version="1" fitness="79.48322527994567" gait="rolling">
    <horizontal>
      <mul>
        <mul>
          <sin>
            <mul>
              <add>
                <div>
                  <segment/>
                  <const value="1.8067916485164015"/>
                </div>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </add>
              <add>
                <cos>
                  <mul>
                    <time/>
                    <const value="0.0"/>
                  </mul>
                </cos>
                <cos>
                  <div>
                    <pi/>
                    <add>
                      <pi/>
                      <lrf/>
                    </add>
                  </div>
                </cos>
              </add>
            </mul>
          </sin>
          <cos>
            <mul>
              <time/>
              <const value="0.0"/>
            </mul>
          </cos>
        </mul>
        <cos>
          <mul>
            <const value="0.0"/>
            <time/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.6963084207394603" range="0.14830222041383057" threshold="0.7387495193088194"/>
  </genotype>
  <genotype version="1" fitness="79.48322527994567" gait="rolling">
    <horizontal>
      <mul>
        <mul>
          <sin>
            <mul>
              <add>
                <div>
                  <segment/>
                  <const value="1.8067916485164015"/>
                </div>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </add>
              <add>
                <cos>
                  <mul>
                    <time/>
                    <const value="0.0"/>
                  </mul>
                </cos>
                <cos>
                  <div>
                    <pi/>
                    <add>
                      <pi/>
                      <lrf/>
                    </add>
                  </div>
                </cos>
              </add>
            </mul>
          </sin>
          <cos>
            <mul>
              <pi/>
              <const value="0.0"/>
            </mul>
          </cos>
        </mul>
        <cos>
          <sub>
            <segment/>
            <segment/>
          </sub>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.6963084207394603" range="0.14830222041383057" threshold="0.7387495193088194"/>
  </genotype>
  <genotype version="1" fitness="79.48322527994567" gait="rolling">
    <horizontal>
      <mul>
        <mul>
          <sin>
            <mul>
              <add>
                <div>
                  <segment/>
                  <const value="1.8067916485164015"/>
                </div>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </add>
              <add>
                <cos>
                  <mul>
                    <time/>
                    <const value="0.0"/>
                  </mul>
                </cos>
                <cos>
                  <div>
                    <pi/>
                    <add>
                      <pi/>
                      <lrf/>
                    </add>
                  </div>
                </cos>
              </add>
            </mul>
          </sin>
          <cos>
            <mul>
              <pi/>
              <const value="0.0"/>
            </mul>
          </cos>
        </mul>
        <cos>
          <mul>
            <segment/>
            <const value="0.0"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.6963084207394603" range="0.14830222041383057" threshold="0.7387495193088194"/>
  </genotype>
  <genotype version="1" fitness="79.48322527994567" gait="rolling">
    <horizontal>
      <mul>
        <mul>
          <sin>
            <mul>
              <add>
                <div>
                  <segment/>
                  <const value="1.8067916485164015"/>
                </div>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </add>
              <add>
                <cos>
                  <mul>
                    <pi/>
                    <const value="0.0"/>
                  </mul>
                </cos>
                <cos>
                  <div>
                    <pi/>
                    <add>
                      <pi/>
                      <lrf/>
                    </add>
                  </div>
                </cos>
              </add>
            </mul>
          </sin>
          <cos>
            <mul>
              <pi/>
              <const value="0.0"/>
            </mul>
          </cos>
        </mul>
        <cos>
          <mul>
            <segment/>
            <const value="0.0"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.6963084207394603" range="0.14830222041383057" threshold="0.7387495193088194"/>
  </genotype>
  <genotype version="1" fitness="72.52808588207475" gait="rolling">
    <horizontal>
      <mul>
        <sin>
          <mul>
            <add>
              <div>
                <segment/>
                <const value="1.8067916485164015"/>
              </div>
              <mul>
                <pi/>
                <time/>
              </mul>
            </add>
            <add>
              <cos>
                <mul>
                  <time/>
                  <const value="0.0"/>
                </mul>
              </cos>
              <cos>
                <div>
                  <pi/>
                  <pi/>
                </div>
              </cos>
            </add>
          </mul>
        </sin>
        <cos>
          <mul>
            <pi/>
            <const value="0.0"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.13259310184049444" range="0.8415225351892041" threshold="0.5657268123077993"/>
  </genotype>
  <genotype version="1" fitness="72.52808588207475" gait="rolling">
    <horizontal>
      <mul>
        <sin>
          <mul>
            <add>
              <div>
                <segment/>
                <const value="1.8067916485164015"/>
              </div>
              <mul>
                <pi/>
                <time/>
              </mul>
            </add>
            <add>
              <cos>
                <mul>
                  <time/>
                  <const value="0.0"/>
                </mul>
              </cos>
              <cos>
                <div>
                  <pi/>
                  <pi/>
                </div>
              </cos>
            </add>
          </mul>
        </sin>
        <cos>
          <mul>
            <pi/>
            <const value="0.0"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.3301392999061068" range="1.677750194318026" threshold="0.70195308287004"/>
  </genotype>
</population>
