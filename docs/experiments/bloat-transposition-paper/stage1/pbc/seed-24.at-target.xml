<genotype version="1" fitness="112.76151114608952" generation="4" gait="sidewinding" sidewinding_index="0.9949">
  <horizontal>
    <sin>
      <add>
        <div>
          <time/>
          <const value="0.47315028276170934"/>
        </div>
        <add>
          <const value="0.9839975104653855"/>
          <segment/>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <cos>
        <add>
          <pi/>
          <adf/>
        </add>
      </cos>
      <div>
        <segment/>
        <adf/>
      </div>
    </mul>
  </vertical>
</genotype>
