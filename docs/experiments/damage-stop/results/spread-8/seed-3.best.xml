<genotype version="1" fitness="107.20066725069584" generation="22" gait="rolling" sidewinding_index="0.9975">
  <horizontal>
    <cos>
      <add>
        <mul>
          <time/>
          <pi/>
        </mul>
        <sub>
          <time/>
          <pi/>
        </sub>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <cos>
          <const value="0.5012203620113118"/>
        </cos>
        <div>
          <segment/>
          <adf/>
        </div>
      </mul>
      <sub>
        <cos>
          <cos>
            <cos>
              <const value="0.1803816918861585"/>
            </cos>
          </cos>
        </cos>
        <div>
          <add>
            <adf/>
            <adf/>
          </add>
          <add>
            <const value="1.2886742811226262"/>
            <const value="0.5543461624072148"/>
          </add>
        </div>
      </sub>
    </mul>
  </vertical>
</genotype>
