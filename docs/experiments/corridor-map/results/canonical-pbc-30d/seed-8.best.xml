<genotype version="1" fitness="85.75566098879484" generation="19" gait="sidewinding" sidewinding_index="0.7453">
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
    <adf/>
  </vertical>
  <sensor orientation="-0.19514985105217386" range="1.085649022308732" threshold="0.5411505732875166"/>
</genotype>
