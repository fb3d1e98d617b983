<genotype version="1" fitness="147.5009737143662" generation="24" gait="sidewinding" sidewinding_index="0.9817">
  <horizontal>
    <sin>
      <add>
        <sub>
          <sub>
            <pi/>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
        <div>
          <const value="0.602708210865968"/>
          <const value="1.1779305129296544"/>
        </div>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <div>
          <add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <sub>
                      <time/>
                      <time/>
                    </sub>
                    <sin>
                      <time/>
                    </sin>
                  </add>
                  <sub>
                    <add>
                      <const value="1.6644673168191522"/>
                      <segment/>
                    </add>
                    <sin>
                      <mul>
                        <adf/>
                        <pi/>
                      </mul>
                    </sin>
                  </sub>
                </sub>
              </cos>
            </cos>
            <const value="1.3209380037964829"/>
          </add>
          <sub>
            <time/>
            <time/>
          </sub>
        </div>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </sub>
      <cos>
        <cos>
          <sub>
            <add>
              <const value="1.6644673168191522"/>
              <segment/>
            </add>
            <sin>
              <sub>
                <segment/>
                <const value="1.3924319933403109"/>
              </sub>
            </sin>
          </sub>
        </cos>
      </cos>
    </sub>
  </vertical>
</genotype>
