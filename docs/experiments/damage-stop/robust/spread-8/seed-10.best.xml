<genotype version="1" fitness="81.03303537442636" generation="25" gait="rolling" sidewinding_index="0.9537">
  <horizontal>
    <sin>
      <add>
        <sub>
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
          <const value="0.7424464957544357"/>
        </sub>
        <div>
          <add>
            <time/>
            <time/>
          </add>
          <cos>
            <const value="1.7685947924098517"/>
          </cos>
        </div>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <const value="0.5865597836000342"/>
    </mul>
  </vertical>
</genotype>
