<genotype version="1" fitness="216.10906782261497" generation="17" gait="sidewinding" sidewinding_index="0.989">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <const value="0.7277260332449007"/>
          <segment/>
        </mul>
        <sub>
          <sin>
            <div>
              <pi/>
              <pi/>
            </div>
          </sin>
          <add>
            <const value="0.05597619726479319"/>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
