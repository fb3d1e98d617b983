<genotype version="1" fitness="108.50070972335436" generation="6" gait="sidewinding" sidewinding_index="0.8959">
  <horizontal>
    <mul>
      <add>
        <sub>
          <sub>
            <segment/>
            <pi/>
          </sub>
          <div>
            <pi/>
            <const value="1.551127884945379"/>
          </div>
        </sub>
        <cos>
          <const value="1.0460741654108963"/>
        </cos>
      </add>
      <sin>
        <add>
          <mul>
            <time/>
            <const value="1.768899347376587"/>
          </mul>
          <sub>
            <time/>
            <add>
              <segment/>
              <const value="0.17437743925630644"/>
            </add>
          </sub>
        </add>
      </sin>
    </mul>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
