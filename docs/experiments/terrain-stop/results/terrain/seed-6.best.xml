<genotype version="1" fitness="167.06341717151727" generation="38" gait="sidewinding" sidewinding_index="0.9644">
  <horizontal>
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
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <cos>
          <const value="0.1803816918861585"/>
        </cos>
        <div>
          <adf/>
          <pi/>
        </div>
      </mul>
      <sub>
        <add>
          <sin>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sin>
          <add>
            <sub>
              <div>
                <add>
                  <cos>
                    <const value="0.5012203620113118"/>
                  </cos>
                  <cos>
                    <time/>
                  </cos>
                </add>
                <sub>
                  <add>
                    <segment/>
                    <time/>
                  </add>
                  <div>
                    <add>
                      <pi/>
                      <pi/>
                    </add>
                    <adf/>
                  </div>
                </sub>
              </div>
              <cos>
                <const value="1.3209380037964829"/>
              </cos>
            </sub>
            <div>
              <pi/>
              <adf/>
            </div>
          </add>
        </add>
        <sub>
          <div>
            <time/>
            <const value="0.09592059341197912"/>
          </div>
          <cos>
            <const value="1.5328784132290818"/>
          </cos>
        </sub>
      </sub>
    </mul>
  </vertical>
</genotype>
