<genotype version="1" fitness="189.94428852680528" generation="71" gait="sidewinding" sidewinding_index="0.9986">
  <horizontal>
    <mul>
      <cos>
        <add>
          <segment/>
          <mul>
            <add>
              <pi/>
              <const value="1.6364257035524712"/>
            </add>
            <time/>
          </mul>
        </add>
      </cos>
      <const value="1.1850855878021282"/>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <mul>
        <const value="1.5854561795641888"/>
        <add>
          <pi/>
          <sin>
            <time/>
          </sin>
        </add>
      </mul>
    </mul>
  </vertical>
</genotype>
