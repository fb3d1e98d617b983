<genotype version="1" fitness="100.26671511942158" generation="18" gait="rolling" sidewinding_index="0.991">
  <horizontal>
    <cos>
      <add>
        <div>
          <time/>
          <const value="1.875513161124358"/>
        </div>
        <add>
          <div>
            <time/>
            <const value="0.4486423425661008"/>
          </div>
          <add>
            <time/>
            <time/>
          </add>
        </add>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <div>
        <adf/>
        <segment/>
      </div>
      <sin>
        <cos>
          <segment/>
        </cos>
      </sin>
    </div>
  </vertical>
</genotype>
