<population size="6">
  <genotype version="1" fitness="198.54162956978723" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <segment/>
              <pi/>
            </div>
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
        <add>
          <div>
            <mul>
              <const value="0.77240622274356"/>
              <cos>
                <segment/>
              </cos>
            </mul>
            <cos>
              <pi/>
            </cos>
          </div>
          <add>
            <const value="1.1639329219020436"/>
            <pi/>
          </add>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="188.1976530318838" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <segment/>
              <pi/>
            </div>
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
        <add>
          <div>
            <mul>
              <const value="0.77240622274356"/>
              <pi/>
            </mul>
            <cos>
              <pi/>
            </cos>
          </div>
          <add>
            <const value="1.1639329219020436"/>
            <pi/>
          </add>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="181.34549609295505" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <segment/>
              <pi/>
            </div>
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
        <div>
          <add>
            <time/>
            <time/>
          </add>
          <pi/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="180.88024487732653" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <segment/>
              <pi/>
            </div>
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
        <add>
          <div>
            <mul>
              <const value="0.77240622274356"/>
              <pi/>
            </mul>
            <segment/>
          </div>
          <add>
            <const value="1.1639329219020436"/>
            <pi/>
          </add>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="173.67807939174415" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <const value="1.4992208153853332"/>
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
            <cos>
              <const value="0.43838005075457587"/>
            </cos>
            <adf/>
          </add>
          <add>
            <const value="0.6540496679926713"/>
            <add>
              <const value="0.2817213611432572"/>
              <pi/>
            </add>
          </add>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="172.40825313975597" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <segment/>
              <pi/>
            </div>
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
        <add>
          <pi/>
          <add>
            <const value="1.1639329219020436"/>
            <pi/>
          </add>
        </add>
      </mul>
    </vertical>
  </genotype>
</population>
