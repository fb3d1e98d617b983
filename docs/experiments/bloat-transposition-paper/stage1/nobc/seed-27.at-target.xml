<genotype version="1" fitness="124.44783062013566" generation="18" gait="sidewinding" sidewinding_index="0.9877">
  <horizontal>
    <div>
      <cos>
        <sub>
          <const value="1.6737139007176371"/>
          <sin>
            <cos>
              <time/>
            </cos>
          </sin>
        </sub>
      </cos>
      <sin>
        <sub>
          <add>
            <div>
              <cos>
                <const value="1.6737139007176371"/>
              </cos>
              <div>
                <sub>
                  <const value="1.6737139007176371"/>
                  <mul>
                    <const value="1.6410815122118743"/>
                    <time/>
                  </mul>
                </sub>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </div>
            </div>
            <sub>
              <segment/>
              <time/>
            </sub>
          </add>
          <mul>
            <pi/>
            <time/>
          </mul>
        </sub>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <div>
      <const value="0.9204536495913951"/>
      <adf/>
    </div>
  </vertical>
</genotype>
