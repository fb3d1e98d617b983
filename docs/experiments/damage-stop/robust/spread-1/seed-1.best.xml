<genotype version="1" fitness="218.24497420758405" generation="15" gait="sidewinding" sidewinding_index="0.9931">
  <horizontal>
    <sin>
      <add>
        <sub>
          <div>
            <segment/>
            <const value="1.7306323622997986"/>
          </div>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <sub>
              <time/>
              <pi/>
            </sub>
          </add>
        </sub>
        <div>
          <cos>
            <const value="1.0913356688191762"/>
          </cos>
          <pi/>
        </div>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <adf/>
      </sin>
    </sin>
  </vertical>
</genotype>
