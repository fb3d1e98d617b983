<genotype version="1" fitness="84.09025105316206" generation="71" gait="sidewinding" sidewinding_index="0.8382">
  <horizontal>
    <div>
      <sin>
        <add>
          <add>
            <add>
              <time/>
              <add>
                <const value="0.6665107311443963"/>
                <const value="0.4910237661666059"/>
              </add>
            </add>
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
          <pi/>
          <const value="1.7218833291270939"/>
        </add>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <add>
        <lrf/>
        <pi/>
      </add>
    </mul>
  </vertical>
  <sensor orientation="-1.441136099723327" range="1.6477353013098448" threshold="0.6574934290856528"/>
</genotype>
