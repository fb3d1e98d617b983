<genotype version="1" fitness="242.84450930824514" generation="30" gait="sidewinding" sidewinding_index="0.9928">
  <horizontal>
    <sin>
      <add>
        <sub>
          <add>
            <sub>
              <add>
                <mul>
                  <pi/>
                  <div>
                    <time/>
                    <const value="1.271994687468961"/>
                  </div>
                </mul>
                <mul>
                  <time/>
                  <pi/>
                </mul>
              </add>
              <time/>
            </sub>
            <div>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
              <pi/>
            </div>
          </add>
          <mul>
            <const value="0.7427194345546417"/>
            <segment/>
          </mul>
        </sub>
        <div>
          <cos>
            <sub>
              <sub>
                <pi/>
                <time/>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </div>
            </sub>
          </cos>
          <pi/>
        </div>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <mul>
          <adf/>
          <const value="0.7727211075953195"/>
        </mul>
      </sin>
    </sin>
  </vertical>
</genotype>
