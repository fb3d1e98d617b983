<population size="6">
  <genotype version="1" fitness="167.20304089435257" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <const value="1.7490037968956014"/>
                <const value="1.7901278611668157"/>
              </add>
              <const value="0.3064394157996091"/>
            </sub>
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
          <adf/>
          <add>
            <pi/>
            <time/>
          </add>
        </mul>
        <div>
          <pi/>
          <sub>
            <time/>
            <div>
              <const value="0.46755691440365466"/>
              <sub>
                <time/>
                <div>
                  <adf/>
                  <time/>
                </div>
              </sub>
            </div>
          </sub>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="166.1302406642234" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <const value="1.7490037968956014"/>
                <const value="1.7901278611668157"/>
              </add>
              <cos>
                <pi/>
              </cos>
            </sub>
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
          <adf/>
          <add>
            <pi/>
            <time/>
          </add>
        </mul>
        <div>
          <add>
            <const value="0.9627568824561707"/>
            <cos>
              <adf/>
            </cos>
          </add>
          <sub>
            <time/>
            <div>
              <cos>
                <cos>
                  <sub>
                    <pi/>
                    <adf/>
                  </sub>
                </cos>
              </cos>
              <sub>
                <add>
                  <segment/>
                  <time/>
                </add>
                <div>
                  <adf/>
                  <time/>
                </div>
              </sub>
            </div>
          </sub>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="165.80036078941916" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="0.25491153570068703"/>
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
            <pi/>
            <adf/>
          </div>
        </mul>
        <mul>
          <adf/>
          <adf/>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="165.77836794779628" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <const value="1.7490037968956014"/>
                <const value="1.7901278611668157"/>
              </add>
              <cos>
                <pi/>
              </cos>
            </sub>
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
          <adf/>
          <add>
            <pi/>
            <time/>
          </add>
        </mul>
        <div>
          <add>
            <const value="0.9627568824561707"/>
            <pi/>
          </add>
          <sub>
            <time/>
            <div>
              <add>
                <cos>
                  <const value="0.5012203620113118"/>
                </cos>
                <adf/>
              </add>
              <sub>
                <add>
                  <segment/>
                  <time/>
                </add>
                <div>
                  <adf/>
                  <time/>
                </div>
              </sub>
            </div>
          </sub>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="164.83488273131687" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sin>
              <const value="1.6803371839427"/>
            </sin>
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
        <adf/>
        <sub>
          <add>
            <time/>
            <segment/>
          </add>
          <const value="0.9526229496553895"/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="164.81326682080856" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <add>
              <const value="1.6851980584421762"/>
              <const value="0.4863937009488075"/>
            </add>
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
          <adf/>
          <add>
            <pi/>
            <time/>
          </add>
        </mul>
        <div>
          <add>
            <const value="0.9627568824561707"/>
            <cos>
              <adf/>
            </cos>
          </add>
          <sub>
            <time/>
            <div>
              <const value="0.46755691440365466"/>
              <sub>
                <time/>
                <div>
                  <adf/>
                  <time/>
                </div>
              </sub>
            </div>
          </sub>
        </div>
      </mul>
    </vertical>
  </genotype>
</population>
