<genotype version="1" fitness="131.6217295160316" generation="25" gait="rolling" sidewinding_index="0.9984">
  <horizontal>
    <mul>
      <sin>
        <div>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <div>
              <time/>
              <const value="0.7913971611576569"/>
            </div>
          </add>
          <sin>
            <cos>
              <const value="0.325984056358829"/>
            </cos>
          </sin>
        </div>
      </sin>
      <sin>
        <cos>
          <const value="0.9850604941661578"/>
        </cos>
      </sin>
    </mul>
  </horizontal>
  <vertical>
    <add>
      <const value="1.2327675821898205"/>
      <sub>
        <sub>
          <segment/>
          <div>
            <segment/>
            <adf/>
          </div>
        </sub>
        <const value="1.9374969929872803"/>
      </sub>
    </add>
  </vertical>
</genotype>
