<genotype version="1" fitness="120.0" generation="19" gait="rolling" sidewinding_index="0.2326">
  <horizontal>
    <cos>
      <add>
        <add>
          <sub>
            <segment/>
            <const value="0.23723346012984114"/>
          </sub>
          <sub>
            <add>
              <mul>
                <cos>
                  <pi/>
                </cos>
                <const value="0.3747977553195978"/>
              </mul>
              <time/>
            </add>
            <cos>
              <pi/>
            </cos>
          </sub>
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
      <pi/>
      <adf/>
    </mul>
  </vertical>
</genotype>
