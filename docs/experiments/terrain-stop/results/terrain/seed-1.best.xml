<genotype version="1" fitness="220.35288836563427" generation="26" gait="tumbling" sidewinding_index="0.1213">
  <horizontal>
    <mul>
      <sin>
        <sub>
          <mul>
            <const value="1.682813784291777"/>
            <time/>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.782254574746251"/>
            </div>
            <sub>
              <time/>
              <const value="1.8972155153142285"/>
            </sub>
          </sub>
        </sub>
      </sin>
      <sub>
        <sub>
          <add>
            <mul>
              <pi/>
              <mul>
                <time/>
                <const value="1.682813784291777"/>
              </mul>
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
        <sub>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <segment/>
              <const value="1.3532737594188071"/>
            </div>
          </sub>
          <div>
            <segment/>
            <const value="1.782254574746251"/>
          </div>
        </sub>
      </sub>
    </mul>
  </horizontal>
  <vertical>
    <sub>
      <add>
        <adf/>
        <const value="1.0013684946431638"/>
      </add>
      <sin>
        <sub>
          <adf/>
          <pi/>
        </sub>
      </sin>
    </sub>
  </vertical>
</genotype>
