<genotype version="1" fitness="99.53897318985364" generation="61" gait="sidewinding" sidewinding_index="0.8202">
  <horizontal>
    <sin>
      <mul>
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
    <div>
      <adf/>
      <div>
        <adf/>
        <lrf/>
      </div>
    </div>
  </vertical>
  <sensor orientation="-1.107953441294881" range="1.1274212358560554" threshold="0.5843154470270953"/>
</genotype>
