<population size="6">
  <genotype version="1" fitness="106.94626648751579" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sub>
              <const value="0.9700209336615173"/>
              <time/>
            </sub>
            <sub>
              <add>
                <segment/>
                <time/>
              </add>
              <sub>
                <pi/>
                <const value="0.4586707192266264"/>
              </sub>
            </sub>
          </sub>
          <cos>
            <mul>
              <const value="1.4996938619265334"/>
              <const value="1.9439121953533145"/>
            </mul>
          </cos>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <sin>
            <div>
              <pi/>
              <segment/>
            </div>
          </sin>
          <mul>
            <adf/>
            <mul>
              <segment/>
              <const value="1.6322134394554741"/>
            </mul>
          </mul>
        </sub>
        <adf/>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="49.21241827162487" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <pi/>
            <segment/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="1.6672431740493565"/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="49.21241827162487" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <pi/>
            <segment/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="1.03051742417329"/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="49.21241827162487" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <pi/>
            <segment/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="1.9489084573843702"/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="48.68339539418627" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <pi/>
            <segment/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <time/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="46.879619477368465" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <pi/>
            <segment/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <segment/>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
