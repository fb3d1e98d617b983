<genotype version="1" fitness="120.0" generation="43" gait="rolling" sidewinding_index="0.1589">
  <horizontal>
    <cos>
      <add>
        <add>
          <sin>
            <cos>
              <const value="1.6336708123661072"/>
            </cos>
          </sin>
          <add>
            <segment/>
            <time/>
          </add>
        </add>
        <div>
          <mul>
            <time/>
            <const value="0.7196207205037877"/>
          </mul>
          <mul>
            <const value="0.741435601076345"/>
            <const value="0.15634177638391544"/>
          </mul>
        </div>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <pi/>
    </mul>
  </vertical>
  <sensor orientation="-1.5542548846527742" range="1.3191425753147503" threshold="0.6860872716437372"/>
</genotype>
