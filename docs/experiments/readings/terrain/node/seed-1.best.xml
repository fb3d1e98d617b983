<genotype version="1" fitness="205.4668251729449" generation="36" gait="sidewinding" sidewinding_index="0.9748">
  <horizontal>
    <cos>
      <sub>
        <div>
          <segment/>
          <const value="1.3353096873468608"/>
        </div>
        <sub>
          <sin>
            <const value="1.411458231907515"/>
          </sin>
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
        <cos>
          <const value="1.3386456481056845"/>
        </cos>
        <div>
          <add>
            <cos>
              <sub>
                <add>
                  <segment/>
                  <const value="1.9242148209842986"/>
                </add>
                <div>
                  <sin>
                    <segment/>
                  </sin>
                  <const value="0.2555599433125786"/>
                </div>
              </sub>
            </cos>
            <sub>
              <add>
                <pi/>
                <segment/>
              </add>
              <sin>
                <sub>
                  <add>
                    <segment/>
                    <segment/>
                  </add>
                  <div>
                    <sin>
                      <segment/>
                    </sin>
                    <const value="0.2555599433125786"/>
                  </div>
                </sub>
              </sin>
            </sub>
          </add>
          <adf/>
        </div>
      </mul>
      <sub>
        <time/>
        <adf/>
      </sub>
    </mul>
  </vertical>
</genotype>
