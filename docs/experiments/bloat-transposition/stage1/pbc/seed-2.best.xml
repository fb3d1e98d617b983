<genotype version="1" fitness="125.67152731935734" generation="6" gait="rolling" sidewinding_index="0.995">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <div>
            <pi/>
            <const value="1.551127884945379"/>
          </div>
          <sub>
            <const value="1.7988576537976524"/>
            <segment/>
          </sub>
        </mul>
        <sub>
          <segment/>
          <time/>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
