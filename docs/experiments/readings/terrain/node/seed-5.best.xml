<genotype version="1" fitness="212.36826325868765" generation="37" gait="sidewinding" sidewinding_index="0.963">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <sub>
            <add>
              <mul>
                <time/>
                <const value="0.8484339754516539"/>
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
          <div>
            <time/>
            <time/>
          </div>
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
    <sub>
      <cos>
        <sub>
          <cos>
            <segment/>
          </cos>
          <sub>
            <adf/>
            <adf/>
          </sub>
        </sub>
      </cos>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </sub>
  </vertical>
</genotype>
