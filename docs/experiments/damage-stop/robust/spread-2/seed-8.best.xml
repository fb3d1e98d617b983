<genotype version="1" fitness="290.9386224749551" generation="12" gait="tumbling" sidewinding_index="0.8675">
  <horizontal>
    <sin>
      <sub>
        <mul>
          <time/>
          <pi/>
        </mul>
        <sub>
          <div>
            <segment/>
            <const value="1.782254574746251"/>
          </div>
          <sub>
            <time/>
            <const value="0.759392874030471"/>
          </sub>
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
