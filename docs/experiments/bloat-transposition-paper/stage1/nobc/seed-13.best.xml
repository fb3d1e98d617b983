<genotype version="1" fitness="101.79404826549063" generation="16" gait="sidewinding" sidewinding_index="0.9915">
  <horizontal>
    <cos>
      <add>
        <time/>
        <add>
          <add>
            <time/>
            <segment/>
          </add>
          <const value="1.1597641915947705"/>
        </add>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <add>
        <time/>
        <const value="0.6348580159240609"/>
      </add>
    </mul>
  </vertical>
</genotype>
