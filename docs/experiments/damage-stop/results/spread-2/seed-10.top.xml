<population size="6">
  <genotype version="1" fitness="274.9999772259325" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <sub>
                <time/>
                <segment/>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </div>
            </add>
            <const value="1.785019314716289"/>
          </div>
          <sub>
            <pi/>
            <time/>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="272.8138955900764" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <sub>
                <time/>
                <segment/>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </div>
            </add>
            <const value="1.785019314716289"/>
          </div>
          <sub>
            <pi/>
            <time/>
          </sub>
        </sub>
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
  <genotype version="1" fitness="213.6072395617115" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <sub>
                <time/>
                <segment/>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </div>
            </add>
            <const value="1.785019314716289"/>
          </div>
          <sub>
            <pi/>
            <time/>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <adf/>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="210.75297417504646" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <sub>
                <time/>
                <segment/>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </div>
            </add>
            <const value="1.785019314716289"/>
          </div>
          <sub>
            <cos>
              <div>
                <div>
                  <segment/>
                  <segment/>
                </div>
                <segment/>
              </div>
            </cos>
            <time/>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <sub>
            <adf/>
            <pi/>
          </sub>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="210.23571420363052" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <sub>
                <time/>
                <segment/>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </div>
            </add>
            <const value="1.785019314716289"/>
          </div>
          <sub>
            <pi/>
            <time/>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <sub>
            <adf/>
            <pi/>
          </sub>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="207.9066008059766" gait="tumbling">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <mul>
                <sub>
                  <time/>
                  <const value="1.8972155153142285"/>
                </sub>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </mul>
              <sub>
                <div>
                  <segment/>
                  <const value="1.3353096873468608"/>
                </div>
                <sub>
                  <time/>
                  <const value="1.8972155153142285"/>
                </sub>
              </sub>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
