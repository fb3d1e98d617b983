<genotype version="1" fitness="120.0" generation="25" gait="rolling" sidewinding_index="0.2262">
  <horizontal>
    <sin>
      <mul>
        <add>
          <add>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <div>
                <pi/>
                <const value="1.2349853181169226"/>
              </div>
            </add>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <div>
              <pi/>
              <time/>
            </div>
          </add>
        </add>
        <cos>
          <const value="0.006798273270723021"/>
        </cos>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <time/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="1.43547537568324" range="1.4003384003413422" threshold="0.3369198687909096"/>
</genotype>
