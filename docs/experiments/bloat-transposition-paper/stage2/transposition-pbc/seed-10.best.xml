<genotype version="1" fitness="63.38457678125958" generation="40" gait="rolling" sidewinding_index="0.3252">
  <horizontal>
    <mul>
      <cos>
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
      </cos>
      <cos>
        <mul>
          <cos>
            <add>
              <segment/>
              <mul>
                <pi/>
                <time/>
              </mul>
            </add>
          </cos>
          <cos>
            <mul>
              <const value="1.1061965940414746"/>
              <const value="0.5412447650023362"/>
            </mul>
          </cos>
        </mul>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <time/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="-0.15612812381035535" range="1.9691406534179146" threshold="0.7704367840074613"/>
</genotype>
