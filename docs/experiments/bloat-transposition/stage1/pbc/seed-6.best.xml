<genotype version="1" fitness="103.03449542323169" generation="8" gait="sidewinding" sidewinding_index="0.9833">
  <horizontal>
    <sin>
      <sub>
        <div>
          <pi/>
          <time/>
        </div>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <segment/>
              <const value="1.8499913424887666"/>
            </add>
          </add>
        </add>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <mul>
          <sin>
            <adf/>
          </sin>
          <sub>
            <pi/>
            <const value="1.940978304281621"/>
          </sub>
        </mul>
        <div>
          <sub>
            <pi/>
            <const value="1.940978304281621"/>
          </sub>
          <cos>
            <const value="1.762578388897878"/>
          </cos>
        </div>
      </mul>
      <sub>
        <mul>
          <pi/>
          <sin>
            <adf/>
          </sin>
        </mul>
        <sin>
          <adf/>
        </sin>
      </sub>
    </sub>
  </vertical>
</genotype>
