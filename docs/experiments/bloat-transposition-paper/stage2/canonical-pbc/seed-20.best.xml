<genotype version="1" fitness="69.02234581751435" generation="65" gait="rolling" sidewinding_index="0.2948">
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
            <time/>
            <segment/>
          </add>
        </add>
        <add>
          <cos>
            <cos>
              <pi/>
            </cos>
          </cos>
          <cos>
            <const value="0.8322908795516735"/>
          </cos>
        </add>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <const value="1.4439504578595466"/>
        <adf/>
      </mul>
      <div>
        <cos>
          <time/>
        </cos>
        <add>
          <time/>
          <adf/>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="-1.2598833450931943" range="1.9739478915368192" threshold="0.30628409390889216"/>
</genotype>
