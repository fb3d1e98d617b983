<genotype version="1" fitness="99.40824574128725" generation="17" gait="rolling" sidewinding_index="0.9976">
  <horizontal>
    <cos>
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
          <const value="1.3532737594188071"/>
          <const value="0.28470312052972946"/>
        </mul>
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
