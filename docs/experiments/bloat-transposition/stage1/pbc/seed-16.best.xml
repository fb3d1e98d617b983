<genotype version="1" fitness="115.91702579606051" generation="5" gait="sidewinding" sidewinding_index="0.9844">
  <horizontal>
    <cos>
      <add>
        <div>
          <time/>
          <const value="0.2891706798415621"/>
        </div>
        <sub>
          <pi/>
          <segment/>
        </sub>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <const value="1.968173032480453"/>
    </div>
  </vertical>
</genotype>
