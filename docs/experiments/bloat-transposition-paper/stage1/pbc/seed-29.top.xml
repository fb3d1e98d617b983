<population size="6">
  <genotype version="1" fitness="104.95187252768993" gait="rolling">
    <horizontal>
      <div>
        <cos>
          <mul>
            <pi/>
            <time/>
          </mul>
        </cos>
        <sin>
          <add>
            <segment/>
            <const value="0.8580253737024943"/>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <sub>
          <sin>
            <const value="0.630968171856477"/>
          </sin>
          <sin>
            <add>
              <pi/>
              <const value="1.8675300977410814"/>
            </add>
          </sin>
        </sub>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="71.08897456538084" gait="rolling">
    <horizontal>
      <div>
        <cos>
          <mul>
            <pi/>
            <time/>
          </mul>
        </cos>
        <sin>
          <add>
            <segment/>
            <const value="0.8580253737024943"/>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <div>
        <pi/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="54.958673732941385" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <add>
            <time/>
            <time/>
          </add>
          <segment/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <sub>
          <sin>
            <const value="1.8888038054286844"/>
          </sin>
          <div>
            <adf/>
            <sub>
              <sin>
                <const value="0.9563747641520834"/>
              </sin>
              <div>
                <time/>
                <pi/>
              </div>
            </sub>
          </div>
        </sub>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="50.796407980016035" gait="rolling">
    <horizontal>
      <div>
        <cos>
          <mul>
            <pi/>
            <time/>
          </mul>
        </cos>
        <sin>
          <sub>
            <mul>
              <const value="1.8050143394039022"/>
              <time/>
            </mul>
            <segment/>
          </sub>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <div>
        <pi/>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="49.701096017634654" gait="rolling">
    <horizontal>
      <div>
        <cos>
          <div>
            <time/>
            <div>
              <const value="0.7184495643723945"/>
              <cos>
                <const value="1.886596583983299"/>
              </cos>
            </div>
          </div>
        </cos>
        <div>
          <cos>
            <mul>
              <pi/>
              <time/>
            </mul>
          </cos>
          <sin>
            <add>
              <segment/>
              <const value="0.8580253737024943"/>
            </add>
          </sin>
        </div>
      </div>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <cos>
            <sub>
              <const value="1.2217996619912574"/>
              <const value="0.08500176835890305"/>
            </sub>
          </cos>
        </cos>
        <mul>
          <div>
            <mul>
              <cos>
                <add>
                  <pi/>
                  <const value="1.8675300977410814"/>
                </add>
              </cos>
              <pi/>
            </mul>
            <add>
              <const value="1.2575465418581617"/>
              <const value="1.9320039753297096"/>
            </add>
          </div>
          <div>
            <mul>
              <time/>
              <time/>
            </mul>
            <add>
              <div>
                <time/>
                <adf/>
              </div>
              <adf/>
            </add>
          </div>
        </mul>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="48.22785389424596" gait="rolling">
    <horizontal>
      <sin>
        <sub>
          <add>
            <time/>
            <pi/>
          </add>
          <segment/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <sub>
          <sin>
            <pi/>
          </sin>
          <div>
            <sin>
              <time/>
            </sin>
            <segment/>
          </div>
        </sub>
      </div>
    </vertical>
  </genotype>
</population>
