<genotype version="1" fitness="188.9271095758631" generation="11" gait="rolling" sidewinding_index="0.9934">
  <horizontal>
    <sin>
      <div>
        <add>
          <time/>
          <segment/>
        </add>
        <sin>
          <sub>
            <cos>
              <pi/>
            </cos>
            <mul>
              <pi/>
              <const value="0.5733234249649499"/>
            </mul>
          </sub>
        </sin>
      </div>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <const value="0.5865597836000342"/>
    </mul>
  </vertical>
</genotype>
