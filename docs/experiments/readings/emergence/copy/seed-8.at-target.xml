<genotype version="1" fitness="111.90720896258445" generation="14" gait="sidewinding" sidewinding_index="0.9931">
  <horizontal>
    <div>
      <segment/>
      <mul>
        <cos>
          <add>
            <add>
              <segment/>
              <add>
                <time/>
                <mul>
                  <cos>
                    <const value="1.6945060693908616"/>
                  </cos>
                  <add>
                    <const value="0.15770671661754343"/>
                    <segment/>
                  </add>
                </mul>
              </add>
            </add>
            <time/>
          </add>
        </cos>
        <const value="1.5008803219182016"/>
      </mul>
    </div>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <div>
        <segment/>
        <segment/>
      </div>
    </div>
  </vertical>
</genotype>
