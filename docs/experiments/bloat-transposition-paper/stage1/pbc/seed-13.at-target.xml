<genotype version="1" fitness="108.74471983940607" generation="28" gait="sidewinding" sidewinding_index="0.938">
  <horizontal>
    <div>
      <add>
        <mul>
          <time/>
          <const value="0.7061229088161289"/>
        </mul>
        <sub>
          <segment/>
          <const value="1.9151957543215585"/>
        </sub>
      </add>
      <sin>
        <sin>
          <add>
            <mul>
              <sub>
                <time/>
                <mul>
                  <const value="0.0319345362945318"/>
                  <pi/>
                </mul>
              </sub>
              <pi/>
            </mul>
            <sub>
              <const value="0.668120200098987"/>
              <add>
                <pi/>
                <segment/>
              </add>
            </sub>
          </add>
        </sin>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <sub>
      <add>
        <adf/>
        <time/>
      </add>
      <cos>
        <const value="1.7048288558889462"/>
      </cos>
    </sub>
  </vertical>
</genotype>
