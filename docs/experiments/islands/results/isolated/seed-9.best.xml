<genotype version="1" fitness="262.5489118821802" generation="59" gait="tumbling" sidewinding_index="0.9651">
  <horizontal>
    <mul>
      <sin>
        <sin>
          <div>
            <pi/>
            <pi/>
          </div>
        </sin>
      </sin>
      <sin>
        <mul>
          <sub>
            <mul>
              <add>
                <const value="0.20154444475074063"/>
                <segment/>
              </add>
              <const value="1.8413993892852158"/>
            </mul>
            <time/>
          </sub>
          <pi/>
        </mul>
      </sin>
    </mul>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <cos>
        <const value="0.09838732599869315"/>
      </cos>
    </div>
  </vertical>
</genotype>
