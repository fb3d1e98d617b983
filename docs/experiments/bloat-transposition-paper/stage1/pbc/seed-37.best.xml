<genotype version="1" fitness="145.54714807324936" generation="15" gait="tumbling" sidewinding_index="0.8408">
  <horizontal>
    <cos>
      <add>
        <sub>
          <div>
            <const value="0.2845088893194929"/>
            <time/>
          </div>
          <div>
            <segment/>
            <pi/>
          </div>
        </sub>
        <sub>
          <segment/>
          <div>
            <time/>
            <const value="0.5054574016729092"/>
          </div>
        </sub>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
