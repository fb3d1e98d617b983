<population size="6">
  <genotype version="1" fitness="81.63858670267767" gait="rolling">
    <horizontal>
      <div>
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
              <const value="1.3532737594188071"/>
            </cos>
          </div>
          <cos>
            <const value="1.3532737594188071"/>
          </cos>
        </mul>
        <cos>
          <mul>
            <lrf/>
            <lrf/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <time/>
          <lrf/>
        </add>
      </mul>
    </vertical>
    <sensor orientation="1.3688600587969875" range="0.9596736229350709" threshold="0.24221147127188833"/>
  </genotype>
  <genotype version="1" fitness="80.71693359122466" gait="rolling">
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
            <lrf/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <time/>
          <lrf/>
        </add>
      </mul>
    </vertical>
    <sensor orientation="1.3688600587969875" range="0.9596736229350709" threshold="0.24221147127188833"/>
  </genotype>
  <genotype version="1" fitness="80.71693359122466" gait="rolling">
    <horizontal>
      <div>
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
                <lrf/>
                <const value="0.0"/>
              </mul>
            </cos>
          </div>
          <cos>
            <mul>
              <lrf/>
              <const value="0.0"/>
            </mul>
          </cos>
        </mul>
        <cos>
          <mul>
            <lrf/>
            <lrf/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <time/>
          <lrf/>
        </add>
      </mul>
    </vertical>
    <sensor orientation="1.3688600587969875" range="0.9596736229350709" threshold="0.24221147127188833"/>
  </genotype>
  <genotype version="1" fitness="80.71693359122466" gait="rolling">
    <horizontal>
      <div>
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
                <const value="1.7642632799730178"/>
                <const value="0.0"/>
              </mul>
            </cos>
          </div>
          <cos>
            <mul>
              <lrf/>
              <const value="0.0"/>
            </mul>
          </cos>
        </mul>
        <cos>
          <mul>
            <lrf/>
            <lrf/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <time/>
          <lrf/>
        </add>
      </mul>
    </vertical>
    <sensor orientation="1.3688600587969875" range="0.9596736229350709" threshold="0.24221147127188833"/>
  </genotype>
  <genotype version="1" fitness="80.71693359122466" gait="rolling">
    <horizontal>
      <div>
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
                <mul>
                  <lrf/>
                  <lrf/>
                </mul>
                <const value="0.0"/>
              </mul>
            </cos>
          </div>
          <cos>
            <mul>
              <mul>
                <lrf/>
                <pi/>
              </mul>
              <const value="0.0"/>
            </mul>
          </cos>
        </mul>
        <cos>
          <mul>
            <lrf/>
            <lrf/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <time/>
          <lrf/>
        </add>
      </mul>
    </vertical>
    <sensor orientation="1.3688600587969875" range="0.9596736229350709" threshold="0.23765299433634385"/>
  </genotype>
  <genotype version="1" fitness="80.71693359122466" gait="rolling">
    <horizontal>
      <div>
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
                <lrf/>
                <lrf/>
              </mul>
            </cos>
          </div>
          <cos>
            <mul>
              <mul>
                <lrf/>
                <lrf/>
              </mul>
              <const value="0.0"/>
            </mul>
          </cos>
        </mul>
        <cos>
          <mul>
            <mul>
              <div>
                <mul>
                  <div>
                    <mul>
                      <lrf/>
                      <const value="0.0"/>
                    </mul>
                    <cos>
                      <mul>
                        <mul>
                          <div>
                            <time/>
                            <cos>
                              <const value="1.3532737594188071"/>
                            </cos>
                          </div>
                          <cos>
                            <mul>
                              <lrf/>
                              <const value="0.0"/>
                            </mul>
                          </cos>
                        </mul>
                        <const value="0.0"/>
                      </mul>
                    </cos>
                  </div>
                  <cos>
                    <mul>
                      <mul>
                        <lrf/>
                        <lrf/>
                      </mul>
                      <const value="0.0"/>
                    </mul>
                  </cos>
                </mul>
                <cos>
                  <mul>
                    <lrf/>
                    <const value="0.0"/>
                  </mul>
                </cos>
              </div>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </mul>
            <const value="0.0"/>
          </mul>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <time/>
          <lrf/>
        </add>
      </mul>
    </vertical>
    <sensor orientation="1.3688600587969875" range="0.9596736229350709" threshold="0.24221147127188833"/>
  </genotype>
</population>
