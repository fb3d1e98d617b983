<genotype version="1" fitness="110.17043870813046" generation="14" gait="rolling" sidewinding_index="0.5078">
  <horizontal>
    <add>
      <cos>
        <segment/>
      </cos>
      <sin>
        <pi/>
      </sin>
    </add>
  </horizontal>
  <vertical>
    <cos>
      <sub>
        <div>
          <div>
            <pi/>
            <const value="0.38111253487471886"/>
          </div>
          <div>
            <const value="1.9201294037551209"/>
            <time/>
          </div>
        </div>
        <add>
          <sub>
            <adf/>
            <const value="0.64413670130848"/>
          </sub>
          <div>
            <segment/>
            <pi/>
          </div>
        </add>
      </sub>
    </cos>
  </vertical>
</genotype>
