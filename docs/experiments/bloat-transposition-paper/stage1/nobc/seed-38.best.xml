<genotype version="1" fitness="127.08176916779489" generation="42" gait="sidewinding" sidewinding_index="0.9982">
  <horizontal>
    <cos>
      <sub>
        <add>
          <time/>
          <segment/>
        </add>
        <div>
          <mul>
            <mul>
              <time/>
              <pi/>
            </mul>
            <cos>
              <const value="0.11958677719950472"/>
            </cos>
          </mul>
          <sub>
            <cos>
              <const value="1.7480062454169887"/>
            </cos>
            <const value="1.5952267134040188"/>
          </sub>
        </div>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <div>
        <add>
          <time/>
          <segment/>
        </add>
        <sin>
          <adf/>
        </sin>
      </div>
      <add>
        <adf/>
        <pi/>
      </add>
    </mul>
  </vertical>
</genotype>
