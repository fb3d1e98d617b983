<genotype version="1" fitness="110.10591881704896" generation="13" gait="sidewinding" sidewinding_index="0.9798">
  <horizontal>
    <sin>
      <sub>
        <mul>
          <sub>
            <time/>
            <const value="1.8972155153142285"/>
          </sub>
          <div>
            <segment/>
            <segment/>
          </div>
        </mul>
        <sub>
          <div>
            <segment/>
            <const value="1.3353096873468608"/>
          </div>
          <sub>
            <time/>
            <const value="1.8972155153142285"/>
          </sub>
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <adf/>
        <pi/>
      </sub>
    </sin>
  </vertical>
</genotype>
