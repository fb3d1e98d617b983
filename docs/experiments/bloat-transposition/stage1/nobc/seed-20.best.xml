<genotype version="1" fitness="112.0642907480829" generation="9" gait="sidewinding" sidewinding_index="0.9583">
  <horizontal>
    <add>
      <mul>
        <sin>
          <sub>
            <sub>
              <const value="1.133777460854665"/>
              <segment/>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
        </sin>
        <add>
          <add>
            <mul>
              <time/>
              <segment/>
            </mul>
            <div>
              <segment/>
              <const value="0.010248040248356238"/>
            </div>
          </add>
          <add>
            <cos>
              <const value="0.9045910316966066"/>
            </cos>
            <sin>
              <time/>
            </sin>
          </add>
        </add>
      </mul>
      <sin>
        <sin>
          <mul>
            <div>
              <mul>
                <pi/>
                <pi/>
              </mul>
              <mul>
                <const value="1.252641007966203"/>
                <const value="1.0487369229523154"/>
              </mul>
            </div>
            <sub>
              <segment/>
              <segment/>
            </sub>
          </mul>
        </sin>
      </sin>
    </add>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <pi/>
    </div>
  </vertical>
</genotype>
