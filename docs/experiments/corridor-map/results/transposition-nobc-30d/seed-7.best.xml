<genotype version="1" fitness="73.47763908436161" generation="62" gait="sidewinding" sidewinding_index="0.7373">
  <horizontal>
    <div>
      <sin>
        <add>
          <add>
            <time/>
            <segment/>
          </add>
          <mul>
            <time/>
            <pi/>
          </mul>
        </add>
      </sin>
      <cos>
        <add>
          <const value="1.630775997277982"/>
          <div>
            <const value="0.0"/>
            <segment/>
          </div>
        </add>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <pi/>
    </mul>
  </vertical>
  <sensor orientation="-0.5128972197906128" range="1.1758839089939084" threshold="0.5181178061492173"/>
</genotype>
