<genotype version="1" fitness="286.67420098246083" generation="26" gait="sidewinding" sidewinding_index="0.9923">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <sub>
            <add>
              <sub>
                <const value="0.8570282926191242"/>
                <const value="1.2907598328481473"/>
              </sub>
              <mul>
                <const value="0.8822433806337524"/>
                <segment/>
              </mul>
            </add>
            <time/>
          </sub>
          <mul>
            <pi/>
            <time/>
          </mul>
        </sub>
        <mul>
          <pi/>
          <time/>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <const value="1.7338097882691106"/>
    </div>
  </vertical>
</genotype>
