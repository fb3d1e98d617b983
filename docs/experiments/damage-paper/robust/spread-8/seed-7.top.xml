<population size="6">
  <genotype version="1" fitness="75.13394779400396" gait="rolling">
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
  <genotype version="1" fitness="71.6058613893582" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <pi/>
          <mul>
            <sub>
              <time/>
              <const value="1.4178482958819878"/>
            </sub>
            <pi/>
          </mul>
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
  <genotype version="1" fitness="71.18394021521793" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <pi/>
          <mul>
            <sub>
              <time/>
              <const value="1.4178482958819878"/>
            </sub>
            <pi/>
          </mul>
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
              <adf/>
              <pi/>
            </mul>
          </sub>
        </sin>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="70.11026707937204" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <pi/>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <sub>
            <div>
              <sin>
                <const value="0.5355516085366121"/>
              </sin>
              <mul>
                <pi/>
                <pi/>
              </mul>
            </div>
            <mul>
              <pi/>
              <pi/>
            </mul>
          </sub>
        </sin>
        <mul>
          <const value="1.4808573216205583"/>
          <adf/>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="70.07008578138506" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <add>
            <pi/>
            <cos>
              <sin>
                <add>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                  <sub>
                    <pi/>
                    <pi/>
                  </sub>
                </add>
              </sin>
            </cos>
          </add>
          <mul>
            <time/>
            <pi/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <const value="0.33867515720059527"/>
        </sin>
        <sin>
          <sub>
            <div>
              <const value="0.7586392485051354"/>
              <adf/>
            </div>
            <mul>
              <adf/>
              <pi/>
            </mul>
          </sub>
        </sin>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="69.73414646422661" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <pi/>
          <mul>
            <sub>
              <time/>
              <const value="1.4178482958819878"/>
            </sub>
            <pi/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <const value="0.5355516085366121"/>
        </sin>
        <sin>
          <mul>
            <const value="1.7321362775153086"/>
            <adf/>
          </mul>
        </sin>
      </div>
    </vertical>
  </genotype>
</population>
