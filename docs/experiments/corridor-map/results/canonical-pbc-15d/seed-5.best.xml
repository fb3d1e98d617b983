<genotype version="1" fitness="81.97443335732945" generation="79" gait="rolling" sidewinding_index="0.7173">
  <horizontal>
    <sin>
      <mul>
        <add>
          <sub>
            <div>
              <time/>
              <const value="0.5627981658633658"/>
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
              <const value="0.6098456747951388"/>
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
          <lrf/>
        </cos>
        <add>
          <const value="1.8197552222891589"/>
          <adf/>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="1.002750077892245" range="1.7604554767583986" threshold="0.6535246693611095"/>
</genotype>
