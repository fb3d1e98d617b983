<population size="6">
  <genotype version="1" fitness="83.52957356029306" gait="undulation">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="0.0"/>
            <lrf/>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <mul>
            <adf/>
            <time/>
          </mul>
          <cos>
            <sin>
              <lrf/>
            </sin>
          </cos>
        </mul>
        <cos>
          <sin>
            <const value="0.6594796589621392"/>
          </sin>
        </cos>
      </mul>
    </vertical>
    <sensor orientation="0.22443307909057975" range="1.6157858223671915" threshold="0.2128745488514743"/>
  </genotype>
  <genotype version="1" fitness="82.9872110203247" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="0.0"/>
            <mul>
              <const value="0.0"/>
              <lrf/>
            </mul>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <adf/>
          <time/>
        </mul>
        <cos>
          <sin>
            <lrf/>
          </sin>
        </cos>
      </mul>
    </vertical>
    <sensor orientation="-1.5303177210911447" range="1.6157858223671915" threshold="0.49052807065425197"/>
  </genotype>
  <genotype version="1" fitness="82.9872110203247" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="0.0"/>
            <mul>
              <cos>
                <mul>
                  <const value="0.0"/>
                  <pi/>
                </mul>
              </cos>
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
            </mul>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <adf/>
          <time/>
        </mul>
        <cos>
          <sin>
            <lrf/>
          </sin>
        </cos>
      </mul>
    </vertical>
    <sensor orientation="-1.5303177210911447" range="1.6157858223671915" threshold="0.49052807065425197"/>
  </genotype>
  <genotype version="1" fitness="82.05426671221652" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="0.0"/>
            <lrf/>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <adf/>
          <time/>
        </mul>
        <cos>
          <sin>
            <lrf/>
          </sin>
        </cos>
      </mul>
    </vertical>
    <sensor orientation="-1.5188878675932191" range="1.632861601743971" threshold="0.14468924133582264"/>
  </genotype>
  <genotype version="1" fitness="82.05426671221652" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="0.0"/>
            <lrf/>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <adf/>
          <time/>
        </mul>
        <cos>
          <sin>
            <lrf/>
          </sin>
        </cos>
      </mul>
    </vertical>
    <sensor orientation="-1.5188878675932191" range="1.632861601743971" threshold="0.2128745488514743"/>
  </genotype>
  <genotype version="1" fitness="82.05426671221652" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="0.0"/>
            <pi/>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <adf/>
          <time/>
        </mul>
        <cos>
          <sin>
            <lrf/>
          </sin>
        </cos>
      </mul>
    </vertical>
    <sensor orientation="-1.5188878675932191" range="1.632861601743971" threshold="0.14468924133582264"/>
  </genotype>
</population>
