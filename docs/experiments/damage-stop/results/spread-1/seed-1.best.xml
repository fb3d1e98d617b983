<genotype version="1" fitness="209.30713002053247" generation="29" gait="sidewinding" sidewinding_index="0.9906">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <pi/>
          <pi/>
        </sub>
        <sub>
          <sub>
            <mul>
              <pi/>
              <pi/>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.3353096873468608"/>
              </div>
              <sub>
                <pi/>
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
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
      <sub>
        <add>
          <time/>
          <const value="1.2444371788086637"/>
        </add>
        <sin>
          <sub>
            <add>
              <time/>
              <segment/>
            </add>
            <sin>
              <sub>
                <add>
                  <const value="0.2555599433125786"/>
                  <segment/>
                </add>
                <sin>
                  <cos>
                    <add>
                      <time/>
                      <segment/>
                    </add>
                  </cos>
                </sin>
              </sub>
            </sin>
          </sub>
        </sin>
      </sub>
    </mul>
  </vertical>
</genotype>
