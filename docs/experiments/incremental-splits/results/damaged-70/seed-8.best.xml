<genotype version="1" fitness="249.86503421252894" generation="77" gait="sidewinding" sidewinding_index="0.9904">
  <horizontal>
    <cos>
      <mul>
        <div>
          <sub>
            <segment/>
            <time/>
          </sub>
          <sub>
            <div>
              <segment/>
              <segment/>
            </div>
            <cos>
              <pi/>
            </cos>
          </sub>
        </div>
        <add>
          <sin>
            <const value="0.3694196320832652"/>
          </sin>
          <sub>
            <sin>
              <sub>
                <const value="1.9417996332457164"/>
                <const value="1.2907598328481473"/>
              </sub>
            </sin>
            <add>
              <sin>
                <sub>
                  <const value="1.9417996332457164"/>
                  <const value="1.0253779440992248"/>
                </sub>
              </sin>
              <sub>
                <cos>
                  <pi/>
                </cos>
                <add>
                  <pi/>
                  <add>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                    <sin>
                      <sub>
                        <const value="1.9417996332457164"/>
                        <const value="1.2907598328481473"/>
                      </sub>
                    </sin>
                  </add>
                </add>
              </sub>
            </add>
          </sub>
        </add>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <sub>
        <add>
          <sin>
            <cos>
              <time/>
            </cos>
          </sin>
          <sin>
            <cos>
              <pi/>
            </cos>
          </sin>
        </add>
        <div>
          <const value="1.6495921749018392"/>
          <sin>
            <add>
              <const value="1.453349931464879"/>
              <const value="0.6430264602324474"/>
            </add>
          </sin>
        </div>
      </sub>
    </mul>
  </vertical>
</genotype>
