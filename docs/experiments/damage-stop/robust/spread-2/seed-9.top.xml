<population size="6">
  <genotype version="1" fitness="258.57829061247645" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <mul>
                  <sub>
                    <const value="0.3345102726911442"/>
                    <const value="0.04574165068071245"/>
                  </sub>
                  <div>
                    <segment/>
                    <const value="1.4708436153728903"/>
                  </div>
                </mul>
                <sub>
                  <div>
                    <segment/>
                    <const value="1.4708436153728903"/>
                  </div>
                  <sub>
                    <time/>
                    <sub>
                      <time/>
                      <segment/>
                    </sub>
                  </sub>
                </sub>
              </sub>
              <div>
                <cos>
                  <const value="1.0913356688191762"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf/>
          <pi/>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="257.97765012498985" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <const value="1.8972155153142285"/>
                <const value="0.04574165068071245"/>
              </sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf/>
          <pi/>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="257.97764951118864" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <const value="1.8972155153142285"/>
                <const value="0.04574165068071245"/>
              </sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="256.16903625300625" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <segment/>
                <time/>
              </sub>
              <div>
                <cos>
                  <const value="1.0913356688191762"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="253.69077339841544" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <segment/>
                <time/>
              </sub>
              <div>
                <cos>
                  <const value="1.0913356688191762"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf/>
          <pi/>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="250.4590522133827" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <sin>
                  <segment/>
                </sin>
                <const value="0.04574165068071245"/>
              </sub>
              <div>
                <cos>
                  <const value="0.4420914248669916"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.4708436153728903"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
</population>
