<genotype version="1" fitness="283.18359847063584" generation="78" gait="sidewinding" sidewinding_index="0.9955">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <div>
            <time/>
            <const value="1.0676202893700495"/>
          </div>
          <pi/>
        </mul>
        <sub>
          <mul>
            <time/>
            <const value="0.6277958985870196"/>
          </mul>
          <sub>
            <mul>
              <div>
                <segment/>
                <const value="1.9905209758586142"/>
              </div>
              <pi/>
            </mul>
            <sub>
              <segment/>
              <mul>
                <div>
                  <time/>
                  <const value="1.0676202893700495"/>
                </div>
                <pi/>
              </mul>
            </sub>
          </sub>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <sub>
        <adf/>
        <segment/>
      </sub>
      <div>
        <sub>
          <adf/>
          <pi/>
        </sub>
        <adf/>
      </div>
    </mul>
  </vertical>
</genotype>
