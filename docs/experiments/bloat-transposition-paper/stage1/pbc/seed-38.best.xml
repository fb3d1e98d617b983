<genotype version="1" fitness="124.22195857620466" generation="9" gait="sidewinding" sidewinding_index="0.8028">
  <horizontal>
    <sin>
      <sub>
        <mul>
          <segment/>
          <const value="0.6609162740595373"/>
        </mul>
        <mul>
          <time/>
          <pi/>
        </mul>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <sub>
        <cos>
          <cos>
            <segment/>
          </cos>
        </cos>
        <sub>
          <time/>
          <adf/>
        </sub>
      </sub>
      <mul>
        <mul>
          <time/>
          <const value="0.28005294820839044"/>
        </mul>
        <mul>
          <const value="0.341606317962867"/>
          <adf/>
        </mul>
      </mul>
    </div>
  </vertical>
</genotype>
