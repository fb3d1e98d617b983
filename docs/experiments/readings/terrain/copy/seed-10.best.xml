<genotype version="1" fitness="226.03255530277247" generation="33" gait="sidewinding" sidewinding_index="0.9879">
  <horizontal>
    <sin>
      <add>
        <sub>
          <add>
            <mul>
              <time/>
              <pi/>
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
        <add>
          <const value="1.929721718187863"/>
          <add>
            <cos>
              <sub>
                <const value="0.12405259815575032"/>
                <pi/>
              </sub>
            </cos>
            <add>
              <segment/>
              <sub>
                <time/>
                <segment/>
              </sub>
            </add>
          </add>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <adf/>
    </sin>
  </vertical>
</genotype>
