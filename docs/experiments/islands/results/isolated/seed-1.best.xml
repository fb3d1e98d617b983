<genotype version="1" fitness="258.8290745401227" generation="76" gait="tumbling" sidewinding_index="0.9865">
  <horizontal>
    <sin>
      <add>
        <segment/>
        <div>
          <add>
            <mul>
              <mul>
                <cos>
                  <sub>
                    <const value="0.5254163523526025"/>
                    <pi/>
                  </sub>
                </cos>
                <time/>
              </mul>
              <const value="0.40841161850333485"/>
            </mul>
            <segment/>
          </add>
          <const value="0.09074069641461668"/>
        </div>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
