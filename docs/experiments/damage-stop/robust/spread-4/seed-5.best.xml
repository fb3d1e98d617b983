<genotype version="1" fitness="145.60428233734743" generation="14" gait="sidewinding" sidewinding_index="0.9857">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <pi/>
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
      <sub>
        <cos>
          <sub>
            <cos>
              <const value="0.5012203620113118"/>
            </cos>
            <pi/>
          </sub>
        </cos>
        <pi/>
      </sub>
    </mul>
  </vertical>
</genotype>
