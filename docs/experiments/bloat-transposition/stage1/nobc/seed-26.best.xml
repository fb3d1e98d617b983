<genotype version="1" fitness="270.89383214729526" generation="9" gait="sidewinding" sidewinding_index="0.9979">
  <horizontal>
    <sin>
      <cos>
        <mul>
          <sub>
            <segment/>
            <time/>
          </sub>
          <div>
            <pi/>
            <const value="0.4355937085973258"/>
          </div>
        </mul>
      </cos>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <pi/>
    </div>
  </vertical>
</genotype>
