<genotype version="1" fitness="66.88454087409359" generation="36" gait="rolling" sidewinding_index="0.3551">
  <horizontal>
    <sin>
      <mul>
        <add>
          <div>
            <segment/>
            <const value="1.3627385520000592"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
        <add>
          <cos>
            <mul>
              <const value="1.1061965940414746"/>
              <const value="0.5412447650023362"/>
            </mul>
          </cos>
          <const value="0.6609747043955059"/>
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
          <time/>
        </cos>
        <add>
          <const value="1.8197552222891589"/>
          <adf/>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="0.5476547794178148" range="1.7856975696918502" threshold="0.036627385619736434"/>
</genotype>
