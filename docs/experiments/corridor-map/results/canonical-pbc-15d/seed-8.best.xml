<genotype version="1" fitness="77.03478079390065" generation="78" gait="rolling" sidewinding_index="0.7043">
  <horizontal>
    <sin>
      <mul>
        <add>
          <sub>
            <div>
              <time/>
              <const value="0.6098456747951388"/>
            </div>
            <div>
              <segment/>
              <pi/>
            </div>
          </sub>
          <add>
            <time/>
            <segment/>
          </add>
        </add>
        <add>
          <cos>
            <mul>
              <const value="1.1061965940414746"/>
              <const value="0.5412447650023362"/>
            </mul>
          </cos>
          <cos>
            <div>
              <pi/>
              <pi/>
            </div>
          </cos>
        </add>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <time/>
        <adf/>
      </mul>
      <div>
        <cos>
          <cos>
            <const value="1.8197552222891589"/>
          </cos>
        </cos>
        <add>
          <const value="1.8197552222891589"/>
          <lrf/>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="-1.487119716728111" range="0.31838563792181274" threshold="0.1603552686562677"/>
</genotype>
