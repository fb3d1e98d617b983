<population size="6">
  <genotype version="1" fitness="68.62155130185755" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <pi/>
        </cos>
        <cos>
          <sub>
            <sub>
              <const value="0.28037420644638544"/>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.5562418571667616" range="1.760111444421108" threshold="0.38190203237841625"/>
  </genotype>
  <genotype version="1" fitness="68.62155130185755" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <pi/>
        </cos>
        <cos>
          <sub>
            <sub>
              <const value="0.28037420644638544"/>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.5562418571667616" range="1.760111444421108" threshold="0.5044360879371103"/>
  </genotype>
  <genotype version="1" fitness="68.62155130185755" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <pi/>
        </cos>
        <cos>
          <sub>
            <sub>
              <const value="0.28037420644638544"/>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.5562418571667616" range="1.0530456970563533" threshold="0.38190203237841625"/>
  </genotype>
  <genotype version="1" fitness="68.62155130185755" gait="rolling">
    <horizontal>
      <div>
        <cos>
          <sub>
            <sub>
              <const value="0.28037420644638544"/>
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
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="0.4100278325637077" range="0.4042281988846139" threshold="0.18773192690534934"/>
  </genotype>
  <genotype version="1" fitness="68.62155130185755" gait="rolling">
    <horizontal>
      <div>
        <cos>
          <sub>
            <sub>
              <const value="0.28037420644638544"/>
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
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="0.4100278325637077" range="1.6209067803369464" threshold="0.38190203237841625"/>
  </genotype>
  <genotype version="1" fitness="68.62155130185755" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <pi/>
        </cos>
        <cos>
          <sub>
            <sub>
              <const value="0.28037420644638544"/>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-0.8775528946973736" range="1.4336208973646611" threshold="0.18376619872435274"/>
  </genotype>
</population>
