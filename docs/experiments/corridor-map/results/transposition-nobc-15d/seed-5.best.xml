<genotype version="1" fitness="82.90125705148668" generation="43" gait="rolling" sidewinding_index="0.5203">
  <horizontal>
    <div>
      <cos>
        <sub>
          <sub>
            <pi/>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
      <cos>
        <sin>
          <div>
            <time/>
            <pi/>
          </div>
        </sin>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <time/>
    </mul>
  </vertical>
  <sensor orientation="-0.20436829202752738" range="1.0129519316276783" threshold="0.5929953342528648"/>
</genotype>
