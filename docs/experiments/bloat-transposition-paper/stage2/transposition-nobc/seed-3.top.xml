<population size="6">
  <genotype version="1" fitness="75.43222150026831" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <cos>
            <pi/>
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
        <cos>
          <mul>
            <sin>
              <lrf/>
            </sin>
            <const value="1.6562715264640129"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <cos>
          <sin>
            <pi/>
          </sin>
        </cos>
      </div>
    </vertical>
    <sensor orientation="0.04319113270418451" range="1.7035741359587493" threshold="0.49981132663717914"/>
  </genotype>
  <genotype version="1" fitness="73.2699303275832" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <cos>
            <pi/>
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
        <cos>
          <mul>
            <sin>
              <lrf/>
            </sin>
            <const value="1.6562715264640129"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <cos>
          <sin>
            <pi/>
          </sin>
        </cos>
      </div>
    </vertical>
    <sensor orientation="-0.6900500851153859" range="1.7035741359587493" threshold="0.49981132663717914"/>
  </genotype>
  <genotype version="1" fitness="69.76929594241962" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <cos>
            <pi/>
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
        <cos>
          <mul>
            <sin>
              <lrf/>
            </sin>
            <const value="1.6562715264640129"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <cos>
          <sin>
            <pi/>
          </sin>
        </cos>
      </div>
    </vertical>
    <sensor orientation="0.04319113270418451" range="0.18407909020689955" threshold="0.38328461326688523"/>
  </genotype>
  <genotype version="1" fitness="69.34602610053369" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <cos>
            <pi/>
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
        <cos>
          <mul>
            <const value="0.0"/>
            <const value="1.6562715264640129"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <cos>
          <lrf/>
        </cos>
      </div>
    </vertical>
    <sensor orientation="0.7576446896856135" range="0.8559941092377852" threshold="0.677945892394924"/>
  </genotype>
  <genotype version="1" fitness="67.76240812944872" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <cos>
            <pi/>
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
        <cos>
          <mul>
            <const value="0.0"/>
            <const value="0.0"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <cos>
          <lrf/>
        </cos>
      </div>
    </vertical>
    <sensor orientation="1.4513943935586737" range="0.32106567118194485" threshold="0.6561064570828119"/>
  </genotype>
  <genotype version="1" fitness="65.61070294076626" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <cos>
            <pi/>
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
        <cos>
          <mul>
            <const value="0.0"/>
            <time/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <cos>
          <sin>
            <pi/>
          </sin>
        </cos>
      </div>
    </vertical>
    <sensor orientation="0.7576446896856135" range="0.18407909020689955" threshold="0.6561064570828119"/>
  </genotype>
</population>
