<genotype version="1" fitness="72.80253613378385" generation="33" gait="undulation" sidewinding_index="0.201">
  <horizontal>
    <div>
      <sin>
        <add>
          <add>
            <time/>
            <segment/>
          </add>
          <mul>
            <time/>
            <pi/>
          </mul>
        </add>
      </sin>
      <cos>
        <add>
          <sin>
            <add>
              <add>
                <time/>
                <segment/>
              </add>
              <mul>
                <time/>
                <pi/>
              </mul>
            </add>
          </sin>
          <div>
            <const value="0.09577139809427959"/>
            <mul>
              <time/>
              <pi/>
            </mul>
          </div>
        </add>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <const value="0.5865597836000342"/>
    </mul>
  </vertical>
  <sensor orientation="-0.4797319407615952" range="1.2419711589029765" threshold="0.404735749194258"/>
</genotype>
