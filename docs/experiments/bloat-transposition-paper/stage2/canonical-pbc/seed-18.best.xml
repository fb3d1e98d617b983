<genotype version="1" fitness="78.23211801612975" generation="40" gait="rolling" sidewinding_index="0.3631">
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
    <mul>
      <div>
        <pi/>
        <lrf/>
      </div>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="0.8851735845690603" range="0.9922623143493642" threshold="0.37334763257672177"/>
</genotype>
