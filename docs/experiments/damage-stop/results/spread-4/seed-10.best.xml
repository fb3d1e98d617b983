<genotype version="1" fitness="146.42428748318412" generation="29" gait="sidewinding" sidewinding_index="0.979">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <pi/>
          <segment/>
        </sub>
        <div>
          <add>
            <time/>
            <const value="0.9630431827121428"/>
          </add>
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
        <pi/>
      </mul>
      <sub>
        <div>
          <const value="1.4159596372639005"/>
          <mul>
            <const value="0.085093510441828"/>
            <segment/>
          </mul>
        </div>
        <cos>
          <sub>
            <cos>
              <segment/>
            </cos>
            <mul>
              <const value="0.085093510441828"/>
              <segment/>
            </mul>
          </sub>
        </cos>
      </sub>
    </mul>
  </vertical>
</genotype>
