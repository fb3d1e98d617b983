<genotype version="1" fitness="76.40558600671714" generation="78" gait="rolling" sidewinding_index="0.8608">
  <horizontal>
    <cos>
      <mul>
        <add>
          <pi/>
          <const value="1.86364338863195"/>
        </add>
        <sub>
          <div>
            <add>
              <const value="0.06464144937625704"/>
              <segment/>
            </add>
            <time/>
          </div>
          <time/>
        </sub>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <adf/>
    </sin>
  </vertical>
</genotype>
