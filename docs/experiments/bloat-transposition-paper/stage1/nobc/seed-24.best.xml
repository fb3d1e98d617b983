<genotype version="1" fitness="108.0617773964632" generation="2" gait="sidewinding" sidewinding_index="0.9933">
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
        <div>
          <time/>
          <adf/>
        </div>
        <add>
          <const value="1.8859489290530338"/>
          <adf/>
        </add>
      </div>
    </mul>
  </vertical>
</genotype>
