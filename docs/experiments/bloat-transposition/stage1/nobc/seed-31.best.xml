<genotype version="1" fitness="187.88832341996184" generation="10" gait="rolling" sidewinding_index="0.9873">
  <horizontal>
    <sin>
      <div>
        <sub>
          <time/>
          <segment/>
        </sub>
        <sub>
          <const value="1.282681767916708"/>
          <const value="0.9788368932883822"/>
        </sub>
      </div>
    </sin>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
