<genotype version="1" fitness="174.57496121296484" generation="32" gait="sidewinding" sidewinding_index="0.9898">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <const value="0.18640869226602064"/>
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
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <cos>
          <div>
            <div>
              <pi/>
              <const value="0.9836597922831019"/>
            </div>
            <const value="1.2265529677155385"/>
          </div>
        </cos>
        <adf/>
      </mul>
      <pi/>
    </mul>
  </vertical>
</genotype>
