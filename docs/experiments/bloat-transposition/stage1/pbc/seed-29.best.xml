<genotype version="1" fitness="117.5814332052376" generation="4" gait="sidewinding" sidewinding_index="0.9683">
  <horizontal>
    <sin>
      <sub>
        <mul>
          <time/>
          <pi/>
        </mul>
        <segment/>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <div>
        <adf/>
        <pi/>
      </div>
      <sin>
        <const value="0.43397124210077065"/>
      </sin>
    </div>
  </vertical>
</genotype>
