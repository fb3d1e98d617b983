<genotype version="1" fitness="100.49779609092059" generation="12" gait="rolling" sidewinding_index="0.7646">
  <horizontal>
    <sub>
      <sin>
        <sub>
          <div>
            <segment/>
            <const value="1.903682055522267"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </sub>
      </sin>
      <sin>
        <cos>
          <time/>
        </cos>
      </sin>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <cos>
        <adf/>
      </cos>
      <sub>
        <const value="1.479904422446338"/>
        <sub>
          <div>
            <div>
              <add>
                <time/>
                <const value="0.7984980713974277"/>
              </add>
              <sin>
                <const value="0.35476124324976666"/>
              </sin>
            </div>
            <adf/>
          </div>
          <add>
            <div>
              <segment/>
              <segment/>
            </div>
            <time/>
          </add>
        </sub>
      </sub>
    </sub>
  </vertical>
</genotype>
