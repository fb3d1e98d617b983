<genotype version="1" fitness="81.63858670267767" generation="70" gait="rolling" sidewinding_index="0.6116">
  <horizontal>
    <div>
      <mul>
        <div>
          <cos>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </div>
            </sub>
          </cos>
          <cos>
            <const value="1.3532737594188071"/>
          </cos>
        </div>
        <cos>
          <const value="1.3532737594188071"/>
        </cos>
      </mul>
      <cos>
        <mul>
          <lrf/>
          <lrf/>
        </mul>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <add>
        <time/>
        <lrf/>
      </add>
    </mul>
  </vertical>
  <sensor orientation="1.3688600587969875" range="0.9596736229350709" threshold="0.24221147127188833"/>
</genotype>
