<genotype version="1" fitness="75.43222150026831" generation="51" gait="rolling" sidewinding_index="0.3514">
  <horizontal>
    <div>
      <mul>
        <cos>
          <pi/>
        </cos>
        <cos>
          <sub>
            <sub>
              <pi/>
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
      <cos>
        <mul>
          <sin>
            <lrf/>
          </sin>
          <const value="1.6562715264640129"/>
        </mul>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <div>
      <mul>
        <adf/>
        <pi/>
      </mul>
      <cos>
        <sin>
          <pi/>
        </sin>
      </cos>
    </div>
  </vertical>
  <sensor orientation="0.04319113270418451" range="1.7035741359587493" threshold="0.49981132663717914"/>
</genotype>
