<genotype version="1" fitness="246.38400190353832" generation="20" gait="sidewinding" sidewinding_index="0.9955">
  <horizontal>
    <sin>
      <sub>
        <mul>
          <pi/>
          <time/>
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
      <sin>
        <sin>
          <mul>
            <const value="0.8044755325065658"/>
            <adf/>
          </mul>
        </sin>
      </sin>
    </sin>
  </vertical>
</genotype>
