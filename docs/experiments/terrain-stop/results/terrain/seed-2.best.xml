<genotype version="1" fitness="203.3939823746521" generation="19" gait="sidewinding" sidewinding_index="0.9849">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <time/>
          <pi/>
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
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <const value="0.48364931778747966"/>
    </mul>
  </vertical>
</genotype>
