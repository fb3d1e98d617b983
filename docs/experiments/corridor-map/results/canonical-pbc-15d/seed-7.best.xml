<genotype version="1" fitness="76.19389900809664" generation="74" gait="rolling" sidewinding_index="0.7373">
  <horizontal>
    <sin>
      <mul>
        <add>
          <sub>
            <div>
              <time/>
              <const value="0.6098456747951388"/>
            </div>
            <div>
              <segment/>
              <pi/>
            </div>
          </sub>
          <add>
            <segment/>
            <time/>
          </add>
        </add>
        <add>
          <cos>
            <mul>
              <const value="0.6098456747951388"/>
              <const value="0.733980586601316"/>
            </mul>
          </cos>
          <cos>
            <div>
              <pi/>
              <pi/>
            </div>
          </cos>
        </add>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <time/>
        <adf/>
      </mul>
      <div>
        <cos>
          <adf/>
        </cos>
        <add>
          <const value="1.5421650349197031"/>
          <lrf/>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="-0.783319027241863" range="1.9092406830035737" threshold="0.2423453619013422"/>
</genotype>
