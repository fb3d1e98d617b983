<genotype version="1" fitness="77.57058115215074" generation="65" gait="rolling" sidewinding_index="0.2789">
  <horizontal>
    <div>
      <cos>
        <sub>
          <sub>
            <const value="0.060692015324942394"/>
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
      <sin>
        <mul>
          <pi/>
          <const value="0.2786098377008561"/>
        </mul>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <mul>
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
        <sub>
          <add>
            <time/>
            <segment/>
          </add>
          <sin>
            <const value="0.06328022483767048"/>
          </sin>
        </sub>
      </mul>
      <sub>
        <add>
          <time/>
          <segment/>
        </add>
        <lrf/>
      </sub>
    </mul>
  </vertical>
  <sensor orientation="1.0999654306585414" range="0.2125706526113608" threshold="0.23226034055367983"/>
</genotype>
