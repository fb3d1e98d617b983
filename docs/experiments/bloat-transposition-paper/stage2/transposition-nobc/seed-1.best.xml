<genotype version="1" fitness="71.50534202921631" generation="52" gait="rolling" sidewinding_index="0.4198">
  <horizontal>
    <mul>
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
      <cos>
        <mul>
          <add>
            <const value="1.664521769695758"/>
            <lrf/>
          </add>
          <cos>
            <const value="1.732386598066008"/>
          </cos>
        </mul>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.7867743294437302"/>
      <mul>
        <adf/>
        <const value="1.0465224725067355"/>
      </mul>
    </mul>
  </vertical>
  <sensor orientation="0.19644166527847484" range="0.906199947301896" threshold="0.6856299920523576"/>
</genotype>
