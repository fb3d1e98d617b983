<genotype version="1" fitness="109.99928161077862" generation="11" gait="sidewinding" sidewinding_index="0.9945">
  <horizontal>
    <sin>
      <sin>
        <sub>
          <segment/>
          <mul>
            <time/>
            <mul>
              <pi/>
              <const value="1.140525119646667"/>
            </mul>
          </mul>
        </sub>
      </sin>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <pi/>
    </div>
  </vertical>
</genotype>
