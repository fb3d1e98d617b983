<population size="6">
  <genotype version="1" fitness="238.38365234006278" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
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
                        <segment/>
                        <time/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </mul>
        </sin>
        <sin>
          <const value="1.750836083830508"/>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.0408134809630416"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="238.38365234006278" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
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
                        <time/>
                        <segment/>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </mul>
        </sin>
        <sin>
          <const value="1.750836083830508"/>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.0408134809630416"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="231.20923803811021" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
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
                      <segment/>
                      <time/>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </mul>
        </sin>
        <sin>
          <const value="1.750836083830508"/>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.0408134809630416"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="231.20923803811021" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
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
                      <segment/>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </mul>
        </sin>
        <sin>
          <const value="1.750836083830508"/>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.0408134809630416"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="228.58355335392594" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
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
                      <segment/>
                      <time/>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </mul>
        </sin>
        <sin>
          <const value="0.8878590428552087"/>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.0408134809630416"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="224.66339770232415" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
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
                    <segment/>
                  </add>
                </add>
              </add>
            </add>
          </mul>
        </sin>
        <sin>
          <const value="1.750836083830508"/>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.0408134809630416"/>
        </div>
      </sin>
    </vertical>
  </genotype>
</population>
