<population size="6">
  <genotype version="1" fitness="289.28810647507413" gait="tumbling">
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
                <time/>
                <sin>
                  <const value="0.6345709428347905"/>
                </sin>
              </sub>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.782254574746251"/>
              </div>
              <sub>
                <time/>
                <const value="1.1961570131872994"/>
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
  <genotype version="1" fitness="288.3885458563543" gait="tumbling">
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
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
              <div>
                <cos>
                  <const value="1.782254574746251"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.782254574746251"/>
              </div>
              <sub>
                <time/>
                <const value="1.1961570131872994"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="259.3669711395393" gait="tumbling">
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
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.682813784291777"/>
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
  <genotype version="1" fitness="248.7502331567323" gait="tumbling">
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
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.782254574746251"/>
              </div>
              <sub>
                <time/>
                <const value="1.1961570131872994"/>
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
  <genotype version="1" fitness="247.4688564435127" gait="tumbling">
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
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
              <div>
                <cos>
                  <const value="1.782254574746251"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.782254574746251"/>
              </div>
              <sub>
                <time/>
                <const value="1.1961570131872994"/>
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
  <genotype version="1" fitness="243.31864157045663" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <segment/>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.682813784291777"/>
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
