<genotype version="1" fitness="120.0" generation="18" gait="rolling" sidewinding_index="0.2124">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <sub>
            <div>
              <const value="0.09634028404319417"/>
              <const value="0.5016283854145918"/>
            </div>
            <add>
              <segment/>
              <time/>
            </add>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
        <mul>
          <time/>
          <pi/>
        </mul>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <mul>
        <sub>
          <sub>
            <sin>
              <const value="0.45654633937413314"/>
            </sin>
            <cos>
              <segment/>
            </cos>
          </sub>
          <segment/>
        </sub>
        <sin>
          <div>
            <pi/>
            <const value="0.5194619713090063"/>
          </div>
        </sin>
      </mul>
      <adf/>
    </div>
  </vertical>
  <sensor orientation="-1.382148073225245" range="0.8948233308174649" threshold="0.5604703909472818"/>
</genotype>
