<genotype version="1" fitness="307.47164362900395" generation="79" gait="sidewinding" sidewinding_index="0.9985">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <sub>
            <sub>
              <sub>
                <sub>
                  <segment/>
                  <time/>
                </sub>
                <mul>
                  <div>
                    <const value="1.0079969857078945"/>
                    <time/>
                  </div>
                  <segment/>
                </mul>
              </sub>
              <pi/>
            </sub>
            <mul>
              <pi/>
              <time/>
            </mul>
          </sub>
          <mul>
            <pi/>
            <time/>
          </mul>
        </sub>
        <mul>
          <const value="0.8115396175250409"/>
          <const value="1.4264241986101633"/>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <sin>
        <sin>
          <adf/>
        </sin>
      </sin>
      <const value="1.1453596289806012"/>
    </div>
  </vertical>
</genotype>
