<genotype version="1" fitness="277.0035133680506" generation="71" gait="tumbling" sidewinding_index="0.9806">
  <horizontal>
    <sin>
      <add>
        <sub>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <const value="0.11197422670519441"/>
          </add>
          <mul>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
            <sin>
              <cos>
                <pi/>
              </cos>
            </sin>
          </mul>
        </sub>
        <time/>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <add>
      <sub>
        <segment/>
        <segment/>
      </sub>
      <adf/>
    </add>
  </vertical>
</genotype>
