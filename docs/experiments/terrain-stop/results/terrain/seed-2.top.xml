<population size="6">
  <genotype version="1" fitness="203.3939823746521" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <pi/>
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
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.48364931778747966"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="183.93874325214355" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <pi/>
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
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="181.58000964430116" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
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
            <div>
              <pi/>
              <time/>
            </div>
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
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="175.0262886307191" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <mul>
              <time/>
              <pi/>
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
          <pi/>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="174.33081806133092" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <segment/>
            <div>
              <mul>
                <const value="1.377775937674404"/>
                <segment/>
              </mul>
              <div>
                <time/>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </div>
            </div>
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
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="164.34049790562173" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <segment/>
            <div>
              <mul>
                <const value="1.377775937674404"/>
                <sub>
                  <time/>
                  <time/>
                </sub>
              </mul>
              <div>
                <time/>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </div>
            </div>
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
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
</population>
