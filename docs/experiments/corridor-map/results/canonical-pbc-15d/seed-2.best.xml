<genotype version="1" fitness="81.18128630474949" generation="52" gait="sidewinding" sidewinding_index="0.7737">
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
        <time/>
        <adf/>
      </mul>
      <div>
        <cos>
          <const value="0.21982217859197672"/>
        </cos>
        <add>
          <add>
            <cos>
              <lrf/>
            </cos>
            <time/>
          </add>
          <adf/>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="0.8679491935996215" range="1.9082564495571182" threshold="0.21596043654395958"/>
</genotype>
