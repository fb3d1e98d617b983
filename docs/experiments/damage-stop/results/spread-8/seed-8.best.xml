<genotype version="1" fitness="80.39758559064892" generation="28" gait="rolling" sidewinding_index="0.9993">
  <horizontal>
    <sin>
      <add>
        <time/>
        <add>
          <time/>
          <add>
            <cos>
              <cos>
                <cos>
                  <pi/>
                </cos>
              </cos>
            </cos>
            <time/>
          </add>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <add>
        <cos>
          <sub>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
            <segment/>
          </sub>
        </cos>
        <sub>
          <div>
            <add>
              <pi/>
              <segment/>
            </add>
            <add>
              <segment/>
              <const value="1.9714249622689397"/>
            </add>
          </div>
          <cos>
            <const value="1.3209380037964829"/>
          </cos>
        </sub>
      </add>
      <mul>
        <sub>
          <adf/>
          <const value="0.5142298240760657"/>
        </sub>
        <pi/>
      </mul>
    </div>
  </vertical>
</genotype>
