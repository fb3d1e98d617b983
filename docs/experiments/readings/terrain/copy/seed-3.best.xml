<genotype version="1" fitness="198.54162956978723" generation="33" gait="sidewinding" sidewinding_index="0.9712">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <div>
            <segment/>
            <pi/>
          </div>
          <segment/>
        </sub>
        <div>
          <time/>
          <cos>
            <const value="1.3532737594188071"/>
          </cos>
        </div>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <add>
        <div>
          <mul>
            <const value="0.77240622274356"/>
            <cos>
              <segment/>
            </cos>
          </mul>
          <cos>
            <pi/>
          </cos>
        </div>
        <add>
          <const value="1.1639329219020436"/>
          <pi/>
        </add>
      </add>
    </mul>
  </vertical>
</genotype>
