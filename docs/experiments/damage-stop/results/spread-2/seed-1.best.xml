<genotype version="1" fitness="280.5197017995445" generation="14" gait="tumbling" sidewinding_index="0.9351">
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
            <const value="1.8302423096383218"/>
          </div>
          <sub>
            <time/>
            <const value="1.8972155153142285"/>
          </sub>
        </sub>
      </sub>
    </sin>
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
