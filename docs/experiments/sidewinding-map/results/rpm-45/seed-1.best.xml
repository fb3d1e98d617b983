<genotype version="1" fitness="190.4351308029046" generation="78" gait="sidewinding" sidewinding_index="0.9894">
  <horizontal>
    <cos>
      <add>
        <div>
          <pi/>
          <segment/>
        </div>
        <mul>
          <sub>
            <time/>
            <segment/>
          </sub>
          <div>
            <const value="1.9371800553512861"/>
            <const value="0.3813610949760575"/>
          </div>
        </mul>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <sub>
        <cos>
          <add>
            <cos>
              <const value="0.041831320933653826"/>
            </cos>
            <cos>
              <const value="0.041831320933653826"/>
            </cos>
          </add>
        </cos>
        <add>
          <cos>
            <const value="0.041831320933653826"/>
          </cos>
          <cos>
            <const value="0.041831320933653826"/>
          </cos>
        </add>
      </sub>
    </mul>
  </vertical>
</genotype>
