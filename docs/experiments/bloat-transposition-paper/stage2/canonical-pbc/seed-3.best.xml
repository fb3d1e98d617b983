<genotype version="1" fitness="81.26515117044784" generation="68" gait="rolling" sidewinding_index="0.4052">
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
            <sub>
              <div>
                <time/>
                <const value="0.5412447650023362"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
        </add>
        <add>
          <cos>
            <mul>
              <const value="1.1061965940414746"/>
              <const value="0.28623659625610176"/>
            </mul>
          </cos>
          <cos>
            <mul>
              <const value="1.1061965940414746"/>
              <const value="0.5412447650023362"/>
            </mul>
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
          <div>
            <pi/>
            <mul>
              <time/>
              <adf/>
            </mul>
          </div>
        </cos>
        <add>
          <const value="1.8197552222891589"/>
          <adf/>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="1.056785881331253" range="0.10081835735622388" threshold="0.5652730345012745"/>
</genotype>
