<genotype version="1" fitness="117.57204747300061" generation="25" gait="rolling" sidewinding_index="0.2209">
  <horizontal>
    <sin>
      <mul>
        <add>
          <add>
            <time/>
            <time/>
          </add>
          <add>
            <add>
              <time/>
              <segment/>
            </add>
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
          </add>
        </add>
        <cos>
          <pi/>
        </cos>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <pi/>
      <div>
        <const value="1.855669620880921"/>
        <adf/>
      </div>
    </mul>
  </vertical>
  <sensor orientation="-0.6592548136754504" range="0.8606984099287702" threshold="0.3747555012819332"/>
</genotype>
