<genotype version="1" fitness="280.55548266538005" generation="23" gait="tumbling" sidewinding_index="0.9921">
  <horizontal>
    <cos>
      <mul>
        <sub>
          <add>
            <sub>
              <add>
                <time/>
                <add>
                  <time/>
                  <segment/>
                </add>
              </add>
              <mul>
                <mul>
                  <const value="0.5733234249649499"/>
                  <segment/>
                </mul>
                <cos>
                  <cos>
                    <pi/>
                  </cos>
                </cos>
              </mul>
            </sub>
            <div>
              <segment/>
              <const value="1.3532737594188071"/>
            </div>
          </add>
          <sub>
            <sub>
              <mul>
                <const value="1.9581104448851177"/>
                <time/>
              </mul>
              <sub>
                <add>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                  <mul>
                    <const value="0.5852426829227912"/>
                    <pi/>
                  </mul>
                </add>
                <mul>
                  <const value="0.7427194345546417"/>
                  <segment/>
                </mul>
              </sub>
            </sub>
            <time/>
          </sub>
        </sub>
        <cos>
          <mul>
            <const value="1.3532737594188071"/>
            <const value="0.28470312052972946"/>
          </mul>
        </cos>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <adf/>
        <pi/>
      </sub>
    </sin>
  </vertical>
</genotype>
