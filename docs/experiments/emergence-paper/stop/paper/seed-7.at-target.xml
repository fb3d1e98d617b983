<genotype version="1" fitness="159.39264233648757" generation="17" gait="rolling" sidewinding_index="0.9897">
  <horizontal>
    <cos>
      <mul>
        <sub>
          <add>
            <const value="0.6959028724405523"/>
            <segment/>
          </add>
          <sub>
            <sub>
              <sub>
                <sub>
                  <const value="1.620001275366973"/>
                  <const value="0.5962422169036208"/>
                </sub>
                <segment/>
              </sub>
              <sub>
                <sub>
                  <sub>
                    <segment/>
                    <time/>
                  </sub>
                  <time/>
                </sub>
                <time/>
              </sub>
            </sub>
            <time/>
          </sub>
        </sub>
        <cos>
          <pi/>
        </cos>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
