<genotype version="1" fitness="100.95477034625593" generation="12" gait="sidewinding" sidewinding_index="0.9595">
  <horizontal>
    <cos>
      <sub>
        <add>
          <add>
            <add>
              <const value="1.8184128118570342"/>
              <cos>
                <const value="0.4388535623262315"/>
              </cos>
            </add>
            <time/>
          </add>
          <time/>
        </add>
        <sub>
          <segment/>
          <time/>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <adf/>
    </sin>
  </vertical>
</genotype>
