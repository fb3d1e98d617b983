<genotype version="1" fitness="165.6345223014557" generation="9" gait="rolling" sidewinding_index="0.1099">
  <horizontal>
    <cos>
      <sub>
        <div>
          <segment/>
          <add>
            <const value="0.621933987886236"/>
            <const value="0.8874085104145177"/>
          </add>
        </div>
        <mul>
          <pi/>
          <time/>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <cos>
      <sub>
        <sub>
          <adf/>
          <adf/>
        </sub>
        <mul>
          <const value="1.8585427298217059"/>
          <adf/>
        </mul>
      </sub>
    </cos>
  </vertical>
</genotype>
