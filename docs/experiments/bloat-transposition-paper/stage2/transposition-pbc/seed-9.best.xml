<genotype version="1" fitness="63.38457678125958" generation="39" gait="rolling" sidewinding_index="0.3252">
  <horizontal>
    <mul>
      <cos>
        <mul>
          <cos>
            <mul>
              <const value="1.1061965940414746"/>
              <const value="0.5412447650023362"/>
            </mul>
          </cos>
          <cos>
            <add>
              <segment/>
              <mul>
                <pi/>
                <time/>
              </mul>
            </add>
          </cos>
        </mul>
      </cos>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <time/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="-1.109129532681699" range="1.8934806368142518" threshold="0.3757673756326138"/>
</genotype>
