<genotype version="1" fitness="133.10307876657654" generation="15" gait="sidewinding" sidewinding_index="0.9957">
  <horizontal>
    <cos>
      <add>
        <segment/>
        <mul>
          <pi/>
          <time/>
        </mul>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <sub>
      <div>
        <mul>
          <adf/>
          <const value="1.4739881776357722"/>
        </mul>
        <cos>
          <pi/>
        </cos>
      </div>
      <div>
        <div>
          <time/>
          <time/>
        </div>
        <mul>
          <const value="1.9977701290060772"/>
          <adf/>
        </mul>
      </div>
    </sub>
  </vertical>
</genotype>
