<genotype version="1" fitness="110.42004188273341" generation="11" gait="rolling" sidewinding_index="0.9992">
  <horizontal>
    <mul>
      <cos>
        <add>
          <sub>
            <const value="1.4084011378193821"/>
            <time/>
          </sub>
          <sub>
            <sub>
              <segment/>
              <const value="1.0192025247602243"/>
            </sub>
            <sub>
              <time/>
              <pi/>
            </sub>
          </sub>
        </add>
      </cos>
      <mul>
        <sin>
          <add>
            <add>
              <div>
                <pi/>
                <const value="1.832511226272858"/>
              </div>
              <div>
                <time/>
                <const value="0.7078065803302411"/>
              </div>
            </add>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
        </sin>
        <sin>
          <div>
            <const value="0.20527271689529014"/>
            <const value="0.8327109488159687"/>
          </div>
        </sin>
      </mul>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <pi/>
    </mul>
  </vertical>
</genotype>
