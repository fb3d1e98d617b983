<genotype version="1" fitness="253.15226573256209" generation="15" gait="tumbling" sidewinding_index="0.9529">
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
            <const value="1.7306323622997986"/>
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
      <adf/>
    </sin>
  </vertical>
</genotype>
