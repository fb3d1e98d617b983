<population size="6">
  <genotype version="1" fitness="82.58071770020233" gait="rolling">
    <horizontal>
      <mul>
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
              <const value="1.1612488295798629"/>
            </mul>
          </cos>
        </div>
        <cos>
          <mul>
            <const value="0.0"/>
            <const value="1.7328538535896882"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <time/>
        </mul>
        <cos>
          <lrf/>
        </cos>
      </div>
    </vertical>
    <sensor orientation="0.8860631865447441" range="0.9672953811399414" threshold="0.5188959038650812"/>
  </genotype>
  <genotype version="1" fitness="82.58071770020233" gait="rolling">
    <horizontal>
      <mul>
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
              <time/>
            </mul>
          </cos>
        </div>
        <cos>
          <mul>
            <const value="0.0"/>
            <const value="1.1612488295798629"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <time/>
        </mul>
        <cos>
          <lrf/>
        </cos>
      </div>
    </vertical>
    <sensor orientation="0.8860631865447441" range="0.9672953811399414" threshold="0.5188959038650812"/>
  </genotype>
  <genotype version="1" fitness="82.58071770020233" gait="rolling">
    <horizontal>
      <mul>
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
              <const value="0.24097806610993566"/>
            </mul>
          </cos>
        </div>
        <cos>
          <mul>
            <const value="0.0"/>
            <const value="1.7328538535896882"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <time/>
        </mul>
        <cos>
          <lrf/>
        </cos>
      </div>
    </vertical>
    <sensor orientation="0.8860631865447441" range="0.9672953811399414" threshold="0.5188959038650812"/>
  </genotype>
  <genotype version="1" fitness="82.58071770020233" gait="rolling">
    <horizontal>
      <mul>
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
              <segment/>
            </mul>
          </cos>
        </div>
        <cos>
          <mul>
            <const value="0.0"/>
            <const value="1.7328538535896882"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <time/>
        </mul>
        <cos>
          <lrf/>
        </cos>
      </div>
    </vertical>
    <sensor orientation="0.8860631865447441" range="0.9672953811399414" threshold="0.5188959038650812"/>
  </genotype>
  <genotype version="1" fitness="82.58071770020233" gait="rolling">
    <horizontal>
      <mul>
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
              <sub>
                <pi/>
                <segment/>
              </sub>
            </mul>
          </cos>
        </div>
        <cos>
          <mul>
            <const value="0.0"/>
            <segment/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <time/>
        </mul>
        <cos>
          <lrf/>
        </cos>
      </div>
    </vertical>
    <sensor orientation="0.8860631865447441" range="0.9672953811399414" threshold="0.5188959038650812"/>
  </genotype>
  <genotype version="1" fitness="82.58071770020233" gait="rolling">
    <horizontal>
      <mul>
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
              <sub>
                <sub>
                  <pi/>
                  <segment/>
                </sub>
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
                      <sin>
                        <pi/>
                      </sin>
                      <const value="1.3532737594188071"/>
                    </mul>
                  </cos>
                </div>
              </sub>
            </mul>
          </cos>
        </div>
        <cos>
          <mul>
            <const value="0.0"/>
            <segment/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf/>
          <time/>
        </mul>
        <cos>
          <lrf/>
        </cos>
      </div>
    </vertical>
    <sensor orientation="0.8860631865447441" range="0.9672953811399414" threshold="0.5188959038650812"/>
  </genotype>
</population>
