<genotype version="1" fitness="128.65161206777108" generation="31" gait="rolling" sidewinding_index="0.4429">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <div>
            <const value="0.20527271689529014"/>
            <const value="0.8327109488159687"/>
          </div>
          <add>
            <sub>
              <time/>
              <segment/>
            </sub>
            <sin>
              <pi/>
            </sin>
          </add>
        </mul>
        <sub>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <segment/>
            <time/>
          </sub>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
