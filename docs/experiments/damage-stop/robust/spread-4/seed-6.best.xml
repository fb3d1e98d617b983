<genotype version="1" fitness="147.4170565402887" generation="26" gait="sidewinding" sidewinding_index="0.9853">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <const value="1.7610928359150455"/>
          <segment/>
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
      <sub>
        <cos>
          <sub>
            <cos>
              <cos>
                <sub>
                  <cos>
                    <cos>
                      <const value="1.2294773066366769"/>
                    </cos>
                  </cos>
                  <div>
                    <time/>
                    <div>
                      <segment/>
                      <const value="1.7353206654862954"/>
                    </div>
                  </div>
                </sub>
              </cos>
            </cos>
            <pi/>
          </sub>
        </cos>
        <pi/>
      </sub>
    </mul>
  </vertical>
</genotype>
