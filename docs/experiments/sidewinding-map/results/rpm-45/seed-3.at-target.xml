<genotype version="1" fitness="108.38767231274551" generation="19" gait="sidewinding" sidewinding_index="0.792">
  <horizontal>
    <sin>
      <add>
        <sub>
          <sub>
            <time/>
            <const value="1.7519273455134705"/>
          </sub>
          <sub>
            <mul>
              <mul>
                <div>
                  <time/>
                  <time/>
                </div>
                <pi/>
              </mul>
              <const value="1.0252436924008388"/>
            </mul>
            <const value="1.26072878712771"/>
          </sub>
        </sub>
        <sub>
          <time/>
          <mul>
            <div>
              <const value="1.8100362101043284"/>
              <time/>
            </div>
            <mul>
              <pi/>
              <segment/>
            </mul>
          </mul>
        </sub>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
