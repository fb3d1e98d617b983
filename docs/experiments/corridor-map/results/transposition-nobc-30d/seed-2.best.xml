<genotype version="1" fitness="79.18100841702667" generation="73" gait="sidewinding" sidewinding_index="0.8198">
  <horizontal>
    <div>
      <sin>
        <add>
          <add>
            <time/>
            <segment/>
          </add>
          <mul>
            <time/>
            <pi/>
          </mul>
        </add>
      </sin>
      <cos>
        <const value="0.7651721002814544"/>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <div>
        <sin>
          <cos>
            <lrf/>
          </cos>
        </sin>
        <lrf/>
      </div>
    </mul>
  </vertical>
  <sensor orientation="-1.0038346446724864" range="1.240213802214516" threshold="0.03901140110102141"/>
</genotype>
