<genotype version="1" fitness="144.70477506477098" generation="6" gait="rolling" sidewinding_index="0.9987">
  <horizontal>
    <sin>
      <add>
        <div>
          <const value="0.0635546525907782"/>
          <time/>
        </div>
        <sin>
          <sub>
            <mul>
              <time/>
              <add>
                <pi/>
                <pi/>
              </add>
            </mul>
            <mul>
              <sub>
                <segment/>
                <segment/>
              </sub>
              <time/>
            </mul>
          </sub>
        </sin>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <const value="1.7338097882691106"/>
    </div>
  </vertical>
</genotype>
