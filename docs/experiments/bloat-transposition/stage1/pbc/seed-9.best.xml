<genotype version="1" fitness="141.3728715534768" generation="17" gait="rolling" sidewinding_index="0.598">
  <horizontal>
    <cos>
      <sub>
        <add>
          <cos>
            <time/>
          </cos>
          <sub>
            <mul>
              <div>
                <pi/>
                <const value="0.8644740685481727"/>
              </div>
              <add>
                <time/>
                <time/>
              </add>
            </mul>
            <sub>
              <segment/>
              <const value="0.011058137476690044"/>
            </sub>
          </sub>
        </add>
        <sin>
          <div>
            <pi/>
            <const value="0.8988843938670819"/>
          </div>
        </sin>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <segment/>
      <adf/>
    </mul>
  </vertical>
</genotype>
