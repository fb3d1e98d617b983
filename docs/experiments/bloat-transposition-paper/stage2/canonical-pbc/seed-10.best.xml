<genotype version="1" fitness="69.87561545469092" generation="43" gait="rolling" sidewinding_index="0.3323">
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
              <const value="0.5412447650023362"/>
              <const value="0.5412447650023362"/>
            </mul>
          </cos>
          <cos>
            <mul>
              <const value="1.8067916485164015"/>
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
        <adf/>
        <pi/>
      </mul>
      <div>
        <cos>
          <adf/>
        </cos>
        <add>
          <const value="1.9665041286403546"/>
          <const value="1.06961295650264"/>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="-0.01977213838043368" range="1.7653307552454527" threshold="0.6713778569967572"/>
</genotype>
