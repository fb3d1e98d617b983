<genotype version="1" fitness="79.20856240050368" generation="51" gait="rolling" sidewinding_index="0.6852">
  <horizontal>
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
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <adf/>
        <div>
          <time/>
          <pi/>
        </div>
      </mul>
      <cos>
        <lrf/>
      </cos>
    </mul>
  </vertical>
  <sensor orientation="0.6243371761263905" range="0.8182249271083258" threshold="0.6495266576024172"/>
</genotype>
