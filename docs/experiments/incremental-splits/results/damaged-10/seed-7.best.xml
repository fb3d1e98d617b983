<genotype version="1" fitness="159.6060494600941" generation="38" gait="rolling" sidewinding_index="0.9909">
  <horizontal>
    <mul>
      <sin>
        <time/>
      </sin>
      <cos>
        <mul>
          <cos>
            <sub>
              <pi/>
              <time/>
            </sub>
          </cos>
          <add>
            <const value="1.7626742103310593"/>
            <add>
              <const value="1.8759183204020633"/>
              <segment/>
            </add>
          </add>
        </mul>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.8490200283921738"/>
      <sin>
        <div>
          <mul>
            <adf/>
            <adf/>
          </mul>
          <mul>
            <adf/>
            <segment/>
          </mul>
        </div>
      </sin>
    </mul>
  </vertical>
</genotype>
