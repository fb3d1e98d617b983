<genotype version="1" fitness="75.99463840827354" generation="0" gait="tumbling" sidewinding_index="0.5095">
  <horizontal>
    <cos>
      <add>
        <div>
          <segment/>
          <const value="1.8067916485164015"/>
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
  <sensor orientation="0.11989684621327545" range="0.7522146526453429" threshold="0.28986473230545573"/>
</genotype>
