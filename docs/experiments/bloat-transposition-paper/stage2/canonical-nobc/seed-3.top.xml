<population size="6">
  <genotype version="1" fitness="77.57058115215074" gait="rolling">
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
  <genotype version="1" fitness="77.57058115215074" gait="rolling">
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
    <sensor orientation="0.4415186532667277" range="0.2125706526113608" threshold="0.23226034055367983"/>
  </genotype>
  <genotype version="1" fitness="77.57058115215074" gait="rolling">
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
    <sensor orientation="1.0999654306585414" range="0.2125706526113608" threshold="0.7253012259217995"/>
  </genotype>
  <genotype version="1" fitness="77.57058115215074" gait="rolling">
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
    <sensor orientation="1.0999654306585414" range="0.2125706526113608" threshold="0.6296359550448551"/>
  </genotype>
  <genotype version="1" fitness="77.57058115215074" gait="rolling">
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
    <sensor orientation="0.5021929191928325" range="0.2125706526113608" threshold="0.6711732068458746"/>
  </genotype>
  <genotype version="1" fitness="77.57058115215074" gait="rolling">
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
    <sensor orientation="0.36797668292843144" range="0.242939531010334" threshold="0.3598295463044516"/>
  </genotype>
</population>
