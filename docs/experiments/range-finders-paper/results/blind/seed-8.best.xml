<genotype version="1" fitness="78.2411947265182" generation="77" gait="rolling" sidewinding_index="0.3961">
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
              <const value="1.8067916485164015"/>
            </div>
          </sub>
          <add>
            <segment/>
            <mul>
              <pi/>
              <time/>
            </mul>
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
        <pi/>
        <adf/>
      </mul>
      <div>
        <cos>
          <time/>
        </cos>
        <add>
          <adf/>
          <pi/>
        </add>
      </div>
    </sub>
  </vertical>
</genotype>
