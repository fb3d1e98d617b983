<genotype version="1" fitness="68.62155130185755" generation="54" gait="rolling" sidewinding_index="0.3311">
  <horizontal>
    <mul>
      <cos>
        <pi/>
      </cos>
      <cos>
        <sub>
          <sub>
            <const value="0.28037420644638544"/>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <pi/>
    </mul>
  </vertical>
  <sensor orientation="-1.5562418571667616" range="1.760111444421108" threshold="0.38190203237841625"/>
</genotype>
