<genotype version="1" fitness="80.32676198835456" generation="75" gait="rolling" sidewinding_index="0.583">
  <horizontal>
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
          <pi/>
        </mul>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <div>
        <adf/>
        <lrf/>
      </div>
      <mul>
        <adf/>
        <time/>
      </mul>
    </mul>
  </vertical>
  <sensor orientation="-0.19833761961327445" range="1.4241408019392217" threshold="0.5660597506233325"/>
</genotype>
