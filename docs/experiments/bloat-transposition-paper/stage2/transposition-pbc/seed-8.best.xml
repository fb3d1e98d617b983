<genotype version="1" fitness="61.22578845342299" generation="69" gait="rolling" sidewinding_index="0.2125">
  <horizontal>
    <mul>
      <div>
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
            <const value="0.0"/>
            <pi/>
          </mul>
        </cos>
      </div>
      <cos>
        <mul>
          <const value="1.1061965940414746"/>
          <const value="0.5412447650023362"/>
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
  <sensor orientation="-0.04868566165918087" range="0.9787524761515597" threshold="0.2658321998712798"/>
</genotype>
