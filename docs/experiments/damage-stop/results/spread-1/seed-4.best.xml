<genotype version="1" fitness="177.68536824491275" generation="28" gait="sidewinding" sidewinding_index="0.9986">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <add>
            <pi/>
            <sub>
              <pi/>
              <segment/>
            </sub>
          </add>
          <const value="0.06957857577968563"/>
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
        <div>
          <adf/>
          <const value="1.3209380037964829"/>
        </div>
      </mul>
      <sub>
        <add>
          <pi/>
          <pi/>
        </add>
        <sin>
          <sub>
            <add>
              <sin>
                <sub>
                  <adf/>
                  <pi/>
                </sub>
              </sin>
              <add>
                <pi/>
                <pi/>
              </add>
            </add>
            <sub>
              <add>
                <pi/>
                <add>
                  <pi/>
                  <pi/>
                </add>
              </add>
              <sub>
                <sub>
                  <segment/>
                  <const value="0.8338895030177347"/>
                </sub>
                <cos>
                  <const value="1.3209380037964829"/>
                </cos>
              </sub>
            </sub>
          </sub>
        </sin>
      </sub>
    </mul>
  </vertical>
</genotype>
