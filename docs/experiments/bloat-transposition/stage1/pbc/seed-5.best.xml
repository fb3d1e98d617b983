<genotype version="1" fitness="100.43003082790692" generation="17" gait="rolling" sidewinding_index="0.6674">
  <horizontal>
    <sin>
      <sub>
        <div>
          <time/>
          <const value="0.342791845501379"/>
        </div>
        <sub>
          <segment/>
          <time/>
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <div>
        <adf/>
        <const value="0.17715605536488233"/>
      </div>
    </sin>
  </vertical>
</genotype>
