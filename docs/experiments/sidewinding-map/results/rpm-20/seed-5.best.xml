<genotype version="1" fitness="212.67955455848016" generation="54" gait="tumbling" sidewinding_index="0.9823">
  <horizontal>
    <sin>
      <sub>
        <div>
          <segment/>
          <const value="1.800282100190378"/>
        </div>
        <sub>
          <time/>
          <sub>
            <time/>
            <sub>
              <div>
                <pi/>
                <const value="1.4074795850606938"/>
              </div>
              <sub>
                <const value="1.3964157096148817"/>
                <mul>
                  <time/>
                  <pi/>
                </mul>
              </sub>
            </sub>
          </sub>
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <adf/>
    </sin>
  </vertical>
</genotype>
