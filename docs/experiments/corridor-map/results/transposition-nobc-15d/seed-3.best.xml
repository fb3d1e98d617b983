<genotype version="1" fitness="80.07720463659332" generation="67" gait="undulation" sidewinding_index="0.6265">
  <horizontal>
    <div>
      <cos>
        <sub>
          <sub>
            <pi/>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
      <cos>
        <lrf/>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
      <time/>
    </mul>
  </vertical>
  <sensor orientation="0.7923832382122269" range="1.67062915473014" threshold="0.06495260623776189"/>
</genotype>
