<genotype version="1" fitness="289.28810647507413" generation="29" gait="tumbling" sidewinding_index="0.1847">
  <horizontal>
    <sin>
      <add>
        <mul>
          <time/>
          <pi/>
        </mul>
        <sub>
          <mul>
            <sub>
              <time/>
              <sin>
                <const value="0.6345709428347905"/>
              </sin>
            </sub>
            <div>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
              <pi/>
            </div>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.782254574746251"/>
            </div>
            <sub>
              <time/>
              <const value="1.1961570131872994"/>
            </sub>
          </sub>
        </sub>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <adf/>
    </sin>
  </vertical>
</genotype>
