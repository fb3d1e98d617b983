<genotype version="1" fitness="103.72755790280974" generation="29" gait="rolling" sidewinding_index="0.9791">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <pi/>
          <segment/>
        </sub>
        <div>
          <time/>
          <const value="0.05382132828942132"/>
        </div>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <pi/>
    </div>
  </vertical>
</genotype>
