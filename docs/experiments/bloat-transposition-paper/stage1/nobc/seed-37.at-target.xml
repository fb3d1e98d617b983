<genotype version="1" fitness="101.84860001971121" generation="19" gait="sidewinding" sidewinding_index="0.9297">
  <horizontal>
    <cos>
      <mul>
        <sub>
          <segment/>
          <const value="0.054867851177519356"/>
        </sub>
        <sin>
          <sin>
            <time/>
          </sin>
        </sin>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <div>
        <adf/>
        <add>
          <pi/>
          <adf/>
        </add>
      </div>
    </sin>
  </vertical>
</genotype>
