<genotype version="1" fitness="100.3513540067102" generation="7" gait="tumbling" sidewinding_index="0.1501">
  <horizontal>
    <div>
      <const value="1.3645051178097525"/>
      <cos>
        <add>
          <div>
            <pi/>
            <const value="0.5866648221029371"/>
          </div>
          <sub>
            <mul>
              <segment/>
              <const value="0.6609162740595373"/>
            </mul>
            <mul>
              <const value="1.333295641928481"/>
              <time/>
            </mul>
          </sub>
        </add>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <sin>
      <adf/>
    </sin>
  </vertical>
</genotype>
