<genotype version="1" fitness="70.26472940985964" generation="78" gait="rolling" sidewinding_index="0.3756">
  <horizontal>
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
                <pi/>
                <cos>
                  <mul>
                    <const value="1.358453346047776"/>
                    <pi/>
                  </mul>
                </cos>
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
            <div>
              <pi/>
              <pi/>
            </div>
          </cos>
          <cos>
            <mul>
              <const value="1.7473250452004498"/>
              <const value="0.5412447650023362"/>
            </mul>
          </cos>
        </add>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <const value="1.923739916396153"/>
        <adf/>
      </mul>
      <div>
        <sin>
          <pi/>
        </sin>
        <cos>
          <time/>
        </cos>
      </div>
    </sub>
  </vertical>
</genotype>
