<genotype version="1" fitness="124.90803193786824" generation="33" gait="sidewinding" sidewinding_index="0.9863">
  <horizontal>
    <sin>
      <mul>
        <div>
          <segment/>
          <mul>
            <const value="1.3624195636645646"/>
            <segment/>
          </mul>
        </div>
        <sub>
          <sub>
            <segment/>
            <div>
              <const value="0.996298664454216"/>
              <const value="0.5085351519496191"/>
            </div>
          </sub>
          <sub>
            <mul>
              <pi/>
              <time/>
            </mul>
            <pi/>
          </sub>
        </sub>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <pi/>
    </div>
  </vertical>
</genotype>
