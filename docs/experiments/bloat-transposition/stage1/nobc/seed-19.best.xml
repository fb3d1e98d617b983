<genotype version="1" fitness="103.70482303545435" generation="22" gait="rolling" sidewinding_index="0.9964">
  <horizontal>
    <cos>
      <sub>
        <add>
          <time/>
          <segment/>
        </add>
        <add>
          <mul>
            <sin>
              <sin>
                <time/>
              </sin>
            </sin>
            <cos>
              <sin>
                <const value="1.082236076917251"/>
              </sin>
            </cos>
          </mul>
          <sub>
            <const value="0.9448912112140024"/>
            <add>
              <segment/>
              <segment/>
            </add>
          </sub>
        </add>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
