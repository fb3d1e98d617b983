<genotype version="1" fitness="120.0" generation="20" gait="rolling" sidewinding_index="0.2144">
  <horizontal>
    <cos>
      <add>
        <add>
          <sub>
            <add>
              <add>
                <sub>
                  <add>
                    <sub>
                      <add>
                        <time/>
                        <segment/>
                      </add>
                      <sin>
                        <pi/>
                      </sin>
                    </sub>
                    <sin>
                      <time/>
                    </sin>
                  </add>
                  <sin>
                    <const value="1.4880510388193862"/>
                  </sin>
                </sub>
                <sin>
                  <const value="1.4880510388193862"/>
                </sin>
              </add>
              <div>
                <mul>
                  <time/>
                  <const value="0.7196207205037877"/>
                </mul>
                <mul>
                  <time/>
                  <const value="0.7196207205037877"/>
                </mul>
              </div>
            </add>
            <const value="1.3269699375979978"/>
          </sub>
          <sin>
            <const value="1.4880510388193862"/>
          </sin>
        </add>
        <div>
          <mul>
            <time/>
            <const value="0.7196207205037877"/>
          </mul>
          <mul>
            <const value="0.741435601076345"/>
            <const value="0.15634177638391544"/>
          </mul>
        </div>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <add>
        <pi/>
        <cos>
          <adf/>
        </cos>
      </add>
      <adf/>
    </mul>
  </vertical>
</genotype>
