<genotype version="1" fitness="75.13394779400396" generation="27" gait="rolling" sidewinding_index="0.9982">
  <horizontal>
    <cos>
      <add>
        <mul>
          <sub>
            <pi/>
            <pi/>
          </sub>
          <div>
            <cos>
              <const value="1.3672247232404586"/>
            </cos>
            <sin>
              <add>
                <mul>
                  <sub>
                    <pi/>
                    <pi/>
                  </sub>
                  <div>
                    <cos>
                      <const value="1.3672247232404586"/>
                    </cos>
                    <sin>
                      <segment/>
                    </sin>
                  </div>
                </mul>
                <add>
                  <mul>
                    <segment/>
                    <const value="0.8598244837080347"/>
                  </mul>
                  <time/>
                </add>
              </add>
            </sin>
          </div>
        </mul>
        <sub>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <pi/>
            <pi/>
          </sub>
        </sub>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <sin>
        <const value="0.5355516085366121"/>
      </sin>
      <sin>
        <sub>
          <div>
            <const value="0.7586392485051354"/>
            <adf/>
          </div>
          <mul>
            <add>
              <const value="0.992561625532097"/>
              <adf/>
            </add>
            <pi/>
          </mul>
        </sub>
      </sin>
    </div>
  </vertical>
</genotype>
