<genotype version="1" fitness="121.11577750812667" generation="11" gait="tumbling" sidewinding_index="0.8476">
  <horizontal>
    <div>
      <cos>
        <mul>
          <mul>
            <pi/>
            <time/>
          </mul>
          <mul>
            <pi/>
            <const value="0.43399477350340443"/>
          </mul>
        </mul>
      </cos>
      <cos>
        <segment/>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <sub>
        <const value="1.2533078025395772"/>
        <pi/>
      </sub>
      <adf/>
    </mul>
  </vertical>
</genotype>
