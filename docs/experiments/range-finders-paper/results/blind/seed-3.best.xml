<genotype version="1" fitness="74.9516883662994" generation="73" gait="undulation" sidewinding_index="0.3563">
  <horizontal>
    <cos>
      <add>
        <time/>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <sub>
                <div>
                  <time/>
                  <const value="0.6098456747951388"/>
                </div>
                <div>
                  <segment/>
                  <pi/>
                </div>
              </sub>
              <add>
                <time/>
                <segment/>
              </add>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <div>
                  <sin>
                    <mul>
                      <const value="1.1061965940414746"/>
                      <const value="0.5412447650023362"/>
                    </mul>
                  </sin>
                  <pi/>
                </div>
                <time/>
              </div>
            </cos>
          </add>
        </mul>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
