<genotype version="1" fitness="71.57279885740205" generation="55" gait="tumbling" sidewinding_index="0.5443">
  <horizontal>
    <cos>
      <add>
        <div>
          <segment/>
          <add>
            <const value="0.764796589302587"/>
            <const value="1.3680638386764519"/>
          </add>
        </div>
        <mul>
          <pi/>
          <time/>
        </mul>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <adf/>
    </sin>
  </vertical>
  <sensor orientation="-1.552525166027495" range="1.5135901802052487" threshold="0.11751343757626613"/>
</genotype>
