<genotype version="1" fitness="248.9815403293854" generation="70" gait="sidewinding" sidewinding_index="0.9935">
  <horizontal>
    <sin>
      <add>
        <time/>
        <sub>
          <mul>
            <time/>
            <pi/>
          </mul>
          <add>
            <mul>
              <sin>
                <add>
                  <pi/>
                  <sin>
                    <pi/>
                  </sin>
                </add>
              </sin>
              <const value="0.18191488947106382"/>
            </mul>
            <div>
              <segment/>
              <const value="1.3458358292499941"/>
            </div>
          </add>
        </sub>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <sin>
          <mul>
            <const value="0.8953827557768563"/>
            <adf/>
          </mul>
        </sin>
      </sin>
    </sin>
  </vertical>
</genotype>
