<genotype version="1" fitness="81.07981435242003" generation="60" gait="rolling" sidewinding_index="0.7384">
  <horizontal>
    <sin>
      <mul>
        <add>
          <sub>
            <div>
              <time/>
              <const value="0.6098456747951388"/>
            </div>
            <div>
              <segment/>
              <pi/>
            </div>
          </sub>
          <add>
            <time/>
            <segment/>
          </add>
        </add>
        <add>
          <cos>
            <mul>
              <const value="1.1061965940414746"/>
              <const value="0.5412447650023362"/>
            </mul>
          </cos>
          <cos>
            <div>
              <pi/>
              <pi/>
            </div>
          </cos>
        </add>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <time/>
        <sin>
          <add>
            <lrf/>
            <adf/>
          </add>
        </sin>
      </mul>
      <const value="0.5574261117823645"/>
    </sub>
  </vertical>
  <sensor orientation="1.5318366304891629" range="1.0602938307612864" threshold="0.07627618685327356"/>
</genotype>
