<genotype version="1" fitness="62.67683919683981" generation="56" gait="rolling" sidewinding_index="0.4696">
  <horizontal>
    <cos>
      <add>
        <div>
          <segment/>
          <const value="1.6541837620838313"/>
        </div>
        <mul>
          <pi/>
          <time/>
        </mul>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <div>
          <adf/>
          <sub>
            <sin>
              <lrf/>
            </sin>
            <time/>
          </sub>
        </div>
        <adf/>
      </sub>
    </sin>
  </vertical>
  <sensor orientation="1.0283702238760961" range="1.439026659346509" threshold="0.5475022163599009"/>
</genotype>
