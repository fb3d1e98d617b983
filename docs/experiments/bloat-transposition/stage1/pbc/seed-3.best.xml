<genotype version="1" fitness="318.74983158007905" generation="26" gait="tumbling" sidewinding_index="0.9928">
  <horizontal>
    <sin>
      <div>
        <div>
          <sub>
            <segment/>
            <time/>
          </sub>
          <const value="0.14108777200738687"/>
        </div>
        <cos>
          <pi/>
        </cos>
      </div>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <const value="0.6131528213810633"/>
      <adf/>
    </mul>
  </vertical>
</genotype>
