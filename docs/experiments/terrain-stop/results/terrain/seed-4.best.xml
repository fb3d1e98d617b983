<genotype version="1" fitness="241.59734955467925" generation="24" gait="sidewinding" sidewinding_index="0.986">
  <horizontal>
    <sin>
      <add>
        <mul>
          <time/>
          <pi/>
        </mul>
        <sub>
          <mul>
            <sub>
              <time/>
              <const value="1.8972155153142285"/>
            </sub>
            <div>
              <cos>
                <const value="1.0913356688191762"/>
              </cos>
              <pi/>
            </div>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.4708436153728903"/>
            </div>
            <sub>
              <time/>
              <const value="1.8972155153142285"/>
            </sub>
          </sub>
        </sub>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <adf/>
    </sin>
  </vertical>
</genotype>
