<genotype version="1" fitness="82.58071770020233" generation="54" gait="rolling" sidewinding_index="0.6398">
  <horizontal>
    <mul>
      <div>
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
        <cos>
          <mul>
            <const value="0.0"/>
            <const value="1.1612488295798629"/>
          </mul>
        </cos>
      </div>
      <cos>
        <mul>
          <const value="0.0"/>
          <const value="1.7328538535896882"/>
        </mul>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <div>
      <mul>
        <adf/>
        <time/>
      </mul>
      <cos>
        <lrf/>
      </cos>
    </div>
  </vertical>
  <sensor orientation="0.8860631865447441" range="0.9672953811399414" threshold="0.5188959038650812"/>
</genotype>
