<genotype version="1" fitness="209.13163893456166" generation="24" gait="sidewinding" sidewinding_index="0.9816">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <sub>
            <add>
              <mul>
                <pi/>
                <mul>
                  <time/>
                  <const value="1.7996308579690568"/>
                </mul>
              </mul>
              <mul>
                <const value="0.5852426829227912"/>
                <pi/>
              </mul>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
        <div>
          <time/>
          <cos>
            <const value="1.3532737594188071"/>
          </cos>
        </div>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <cos>
          <const value="0.5012203620113118"/>
        </cos>
        <adf/>
      </mul>
      <sub>
        <pi/>
        <sin>
          <sub>
            <add>
              <time/>
              <segment/>
            </add>
            <sin>
              <sub>
                <add>
                  <time/>
                  <segment/>
                </add>
                <sin>
                  <sub>
                    <add>
                      <cos>
                        <const value="0.5012203620113118"/>
                      </cos>
                      <cos>
                        <const value="0.5012203620113118"/>
                      </cos>
                    </add>
                    <adf/>
                  </sub>
                </sin>
              </sub>
            </sin>
          </sub>
        </sin>
      </sub>
    </mul>
  </vertical>
</genotype>
