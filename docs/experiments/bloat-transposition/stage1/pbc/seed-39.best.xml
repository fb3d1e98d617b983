<genotype version="1" fitness="115.61230761964036" generation="28" gait="rolling" sidewinding_index="0.986">
  <horizontal>
    <div>
      <sub>
        <sub>
          <cos>
            <const value="1.8075979910763305"/>
          </cos>
          <cos>
            <const value="0.5110623441185869"/>
          </cos>
        </sub>
        <mul>
          <segment/>
          <const value="1.587891433581053"/>
        </mul>
      </sub>
      <mul>
        <mul>
          <sin>
            <sub>
              <sub>
                <time/>
                <pi/>
              </sub>
              <segment/>
            </sub>
          </sin>
          <cos>
            <mul>
              <time/>
              <div>
                <pi/>
                <const value="0.7856912316050559"/>
              </div>
            </mul>
          </cos>
        </mul>
        <div>
          <pi/>
          <const value="0.7856912316050559"/>
        </div>
      </mul>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <pi/>
      <div>
        <const value="0.7334472487448049"/>
        <adf/>
      </div>
    </mul>
  </vertical>
</genotype>
