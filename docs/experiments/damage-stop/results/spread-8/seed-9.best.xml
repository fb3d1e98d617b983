<genotype version="1" fitness="103.8409394611703" generation="24" gait="rolling" sidewinding_index="0.9917">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <div>
            <time/>
            <cos>
              <const value="1.8885057590526744"/>
            </cos>
          </div>
          <sub>
            <time/>
            <const value="0.3353416831152827"/>
          </sub>
        </sub>
        <div>
          <segment/>
          <mul>
            <add>
              <const value="0.7055498818351327"/>
              <pi/>
            </add>
            <add>
              <pi/>
              <const value="1.288995346994306"/>
            </add>
          </mul>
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
          <add>
            <cos>
              <sub>
                <cos>
                  <segment/>
                </cos>
                <div>
                  <add>
                    <adf/>
                    <const value="1.0013684946431638"/>
                  </add>
                  <add>
                    <const value="0.22681932472160815"/>
                    <pi/>
                  </add>
                </div>
              </sub>
            </cos>
            <sub>
              <const value="1.0681027340054126"/>
              <const value="1.3209380037964829"/>
            </sub>
          </add>
          <adf/>
        </div>
      </mul>
      <const value="1.5994142628126122"/>
    </mul>
  </vertical>
</genotype>
