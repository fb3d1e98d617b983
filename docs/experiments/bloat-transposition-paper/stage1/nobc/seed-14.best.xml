<genotype version="1" fitness="110.43583657076495" generation="44" gait="rolling" sidewinding_index="0.9379">
  <horizontal>
    <sin>
      <mul>
        <sin>
          <time/>
        </sin>
        <segment/>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <const value="0.23729818566431793"/>
    </div>
  </vertical>
</genotype>
