<population size="6">
  <genotype version="1" fitness="80.32676198835456" gait="rolling">
    <horizontal>
      <div>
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
            <const value="0.0"/>
            <pi/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <adf/>
          <lrf/>
        </div>
        <mul>
          <adf/>
          <time/>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="-0.19833761961327445" range="1.4241408019392217" threshold="0.5660597506233325"/>
  </genotype>
  <genotype version="1" fitness="77.92567619206685" gait="rolling">
    <horizontal>
      <div>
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
            <const value="0.0"/>
            <const value="1.6695125709154417"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <adf/>
          <lrf/>
        </div>
        <mul>
          <adf/>
          <time/>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="0.2192541379894586" range="1.8702933993952724" threshold="0.6161311945321042"/>
  </genotype>
  <genotype version="1" fitness="77.4297169595124" gait="rolling">
    <horizontal>
      <div>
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
            <lrf/>
            <pi/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <adf/>
          <lrf/>
        </div>
        <mul>
          <adf/>
          <time/>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="0.2192541379894586" range="1.6227800511902069" threshold="0.5175743203070114"/>
  </genotype>
  <genotype version="1" fitness="77.13566934030985" gait="rolling">
    <horizontal>
      <div>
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
            <lrf/>
            <pi/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.4041148323989867"/>
        <mul>
          <adf/>
          <time/>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="-0.19833761961327445" range="1.0310516491558208" threshold="0.773646088990312"/>
  </genotype>
  <genotype version="1" fitness="76.04193505360901" gait="rolling">
    <horizontal>
      <div>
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
          <pi/>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <adf/>
        </cos>
        <mul>
          <const value="1.0958265766293895"/>
          <mul>
            <const value="0.4041148323989867"/>
            <mul>
              <adf/>
              <time/>
            </mul>
          </mul>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="-0.25393347478530104" range="1.8361753678703565" threshold="0.5934128244959112"/>
  </genotype>
  <genotype version="1" fitness="76.04193505360901" gait="rolling">
    <horizontal>
      <div>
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
          <pi/>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <adf/>
        </cos>
        <mul>
          <const value="1.0958265766293895"/>
          <mul>
            <const value="0.4041148323989867"/>
            <mul>
              <adf/>
              <time/>
            </mul>
          </mul>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="-1.130239896567597" range="0.9382837298521599" threshold="0.6161311945321042"/>
  </genotype>
</population>
