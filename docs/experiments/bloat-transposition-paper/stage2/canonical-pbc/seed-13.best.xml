<genotype version="1" fitness="62.97557867896184" generation="4" gait="rolling" sidewinding_index="0.4327">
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
            <time/>
            <segment/>
          </add>
        </add>
        <add>
          <cos>
            <mul>
              <const value="1.1061965940414746"/>
              <const value="0.5412447650023362"/>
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
        <pi/>
        <adf/>
      </mul>
      <div>
        <cos>
          <sin>
            <segment/>
          </sin>
        </cos>
        <add>
          <const value="1.8197552222891589"/>
          <adf/>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="0.3574871406331346" range="0.10499843188996948" threshold="0.7150321255967627"/>
</genotype>
