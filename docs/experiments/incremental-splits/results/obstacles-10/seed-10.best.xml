<genotype version="1" fitness="293.5910925841916" generation="69" gait="tumbling" sidewinding_index="0.9456">
  <horizontal>
    <cos>
      <add>
        <cos>
          <sin>
            <add>
              <sub>
                <const value="1.1259113114124863"/>
                <segment/>
              </sub>
              <sub>
                <const value="0.9323096673515565"/>
                <div>
                  <div>
                    <sub>
                      <time/>
                      <segment/>
                    </sub>
                    <pi/>
                  </div>
                  <mul>
                    <mul>
                      <const value="0.37973143753383365"/>
                      <time/>
                    </mul>
                    <add>
                      <time/>
                      <div>
                        <sub>
                          <time/>
                          <segment/>
                        </sub>
                        <pi/>
                      </div>
                    </add>
                  </mul>
                </div>
              </sub>
            </add>
          </sin>
        </cos>
        <sub>
          <pi/>
          <sub>
            <mul>
              <mul>
                <const value="0.21280900696760674"/>
                <time/>
              </mul>
              <add>
                <time/>
                <pi/>
              </add>
            </mul>
            <add>
              <sub>
                <const value="1.1259113114124863"/>
                <segment/>
              </sub>
              <sub>
                <const value="0.9323096673515565"/>
                <div>
                  <div>
                    <sub>
                      <time/>
                      <segment/>
                    </sub>
                    <pi/>
                  </div>
                  <mul>
                    <sin>
                      <const value="0.42963137803130924"/>
                    </sin>
                    <sub>
                      <pi/>
                      <const value="1.1538788630075913"/>
                    </sub>
                  </mul>
                </div>
              </sub>
            </add>
          </sub>
        </sub>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <cos>
        <div>
          <add>
            <const value="0.4474599980076406"/>
            <pi/>
          </add>
          <const value="1.2308503164083586"/>
        </div>
      </cos>
      <adf/>
    </mul>
  </vertical>
</genotype>
