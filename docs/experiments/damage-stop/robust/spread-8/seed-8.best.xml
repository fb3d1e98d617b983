<genotype version="1" fitness="129.73318920845787" generation="22" gait="rolling" sidewinding_index="0.999">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <cos>
            <sin>
              <add>
                <add>
                  <cos>
                    <pi/>
                  </cos>
                  <mul>
                    <pi/>
                    <segment/>
                  </mul>
                </add>
                <mul>
                  <cos>
                    <const value="1.3532737594188071"/>
                  </cos>
                  <div>
                    <segment/>
                    <mul>
                      <const value="0.6776953472944138"/>
                      <pi/>
                    </mul>
                  </div>
                </mul>
              </add>
            </sin>
          </cos>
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
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <const value="0.48364931778747966"/>
    </mul>
  </vertical>
</genotype>
