<genotype version="1" fitness="120.17211211806841" generation="10" gait="tumbling" sidewinding_index="0.9817">
  <horizontal>
    <div>
      <mul>
        <const value="0.8598180000100022"/>
        <time/>
      </mul>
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
                <const value="1.418303920603997"/>
              </div>
            </sub>
            <add>
              <sin>
                <sub>
                  <time/>
                  <pi/>
                </sub>
              </sin>
              <sin>
                <const value="0.008282806419498856"/>
              </sin>
            </add>
          </add>
          <add>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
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
    </div>
  </horizontal>
  <vertical>
    <add>
      <adf/>
      <adf/>
    </add>
  </vertical>
</genotype>
