<genotype version="1" fitness="167.95957024717117" generation="53" gait="sidewinding" sidewinding_index="0.9896">
  <horizontal>
    <cos>
      <add>
        <segment/>
        <mul>
          <mul>
            <pi/>
            <time/>
          </mul>
          <add>
            <const value="1.1399959518991511"/>
            <const value="0.8595750814867975"/>
          </add>
        </mul>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <const value="1.1674367853284893"/>
        <segment/>
      </mul>
      <sin>
        <adf/>
      </sin>
    </mul>
  </vertical>
</genotype>
