<genotype version="1" fitness="98.57787614047147" generation="16" gait="rolling" sidewinding_index="0.8017">
  <horizontal>
    <sin>
      <mul>
        <sub>
          <sin>
            <time/>
          </sin>
          <add>
            <time/>
            <segment/>
          </add>
        </sub>
        <sin>
          <sub>
            <cos>
              <sub>
                <mul>
                  <pi/>
                  <const value="1.8587223022297252"/>
                </mul>
                <time/>
              </sub>
            </cos>
            <const value="0.10079196598507045"/>
          </sub>
        </sin>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <div>
          <mul>
            <mul>
              <adf/>
              <const value="1.8879622103994411"/>
            </mul>
            <sin>
              <const value="0.0938948011474221"/>
            </sin>
          </mul>
          <cos>
            <div>
              <adf/>
              <const value="0.9658320480675966"/>
            </div>
          </cos>
        </div>
      </sin>
    </sin>
  </vertical>
</genotype>
