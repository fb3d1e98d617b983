<genotype version="1" fitness="79.48322527994567" generation="51" gait="rolling" sidewinding_index="0.3252">
  <horizontal>
    <mul>
      <mul>
        <sin>
          <mul>
            <add>
              <div>
                <segment/>
                <const value="1.8067916485164015"/>
              </div>
              <mul>
                <pi/>
                <time/>
              </mul>
            </add>
            <add>
              <cos>
                <mul>
                  <time/>
                  <const value="0.0"/>
                </mul>
              </cos>
              <cos>
                <div>
                  <pi/>
                  <add>
                    <pi/>
                    <lrf/>
                  </add>
                </div>
              </cos>
            </add>
          </mul>
        </sin>
        <cos>
          <mul>
            <time/>
            <const value="0.0"/>
          </mul>
        </cos>
      </mul>
      <cos>
        <mul>
          <const value="0.0"/>
          <time/>
        </mul>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <time/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="0.6963084207394603" range="0.14830222041383057" threshold="0.7387495193088194"/>
</genotype>
