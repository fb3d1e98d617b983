<genotype version="1" fitness="311.22914171198005" generation="79" gait="sidewinding" sidewinding_index="0.9864">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <sub>
            <add>
              <sub>
                <const value="1.891337477514089"/>
                <add>
                  <sin>
                    <pi/>
                  </sin>
                  <sub>
                    <pi/>
                    <const value="0.6807672588710929"/>
                  </sub>
                </add>
              </sub>
              <mul>
                <const value="0.8822433806337524"/>
                <segment/>
              </mul>
            </add>
            <time/>
          </sub>
          <mul>
            <pi/>
            <time/>
          </mul>
        </sub>
        <mul>
          <pi/>
          <time/>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <const value="1.2845179982833694"/>
    </div>
  </vertical>
</genotype>
