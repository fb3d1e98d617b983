<population size="6">
  <genotype version="1" fitness="81.97002057006095" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sub>
                <add>
                  <mul>
                    <const value="1.4661089754538856"/>
                    <pi/>
                  </mul>
                  <mul>
                    <const value="0.5852426829227912"/>
                    <pi/>
                  </mul>
                </add>
                <mul>
                  <const value="0.7427194345546417"/>
                  <segment/>
                </mul>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.4661089754538856"/>
                </cos>
              </div>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.49499440653429727"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="79.79344464101796" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <sub>
              <sub>
                <sub>
                  <pi/>
                  <segment/>
                </sub>
                <div>
                  <time/>
                  <cos>
                    <const value="1.4661089754538856"/>
                  </cos>
                </div>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </div>
            </sub>
            <div>
              <cos>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
              </cos>
              <sin>
                <div>
                  <pi/>
                  <pi/>
                </div>
              </sin>
            </div>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <cos>
          <sub>
            <div>
              <const value="1.8342884015294336"/>
              <adf/>
            </div>
            <mul>
              <adf/>
              <const value="1.8342884015294336"/>
            </mul>
          </sub>
        </cos>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="78.12268171835626" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <time/>
              <cos>
                <const value="1.4661089754538856"/>
              </cos>
            </div>
            <add>
              <time/>
              <add>
                <sub>
                  <sub>
                    <sub>
                      <pi/>
                      <segment/>
                    </sub>
                    <div>
                      <time/>
                      <cos>
                        <const value="1.4661089754538856"/>
                      </cos>
                    </div>
                  </sub>
                  <div>
                    <time/>
                    <cos>
                      <const value="1.3532737594188071"/>
                    </cos>
                  </div>
                </sub>
                <div>
                  <cos>
                    <div>
                      <const value="0.18899937979179748"/>
                      <pi/>
                    </div>
                  </cos>
                  <sin>
                    <div>
                      <pi/>
                      <pi/>
                    </div>
                  </sin>
                </div>
              </add>
            </add>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.4661089754538856"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.49499440653429727"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="70.7577215811266" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <time/>
              <cos>
                <const value="1.4661089754538856"/>
              </cos>
            </div>
            <add>
              <time/>
              <add>
                <sub>
                  <sub>
                    <sub>
                      <pi/>
                      <segment/>
                    </sub>
                    <div>
                      <time/>
                      <cos>
                        <const value="1.4661089754538856"/>
                      </cos>
                    </div>
                  </sub>
                  <div>
                    <time/>
                    <cos>
                      <const value="1.3532737594188071"/>
                    </cos>
                  </div>
                </sub>
                <div>
                  <cos>
                    <cos>
                      <segment/>
                    </cos>
                  </cos>
                  <sin>
                    <div>
                      <pi/>
                      <pi/>
                    </div>
                  </sin>
                </div>
              </add>
            </add>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.4661089754538856"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.49499440653429727"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="69.44065268681354" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <pi/>
            <div>
              <time/>
              <const value="1.271994687468961"/>
            </div>
          </mul>
          <mul>
            <time/>
            <pi/>
          </mul>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.5865597836000342"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="65.24338937932363" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <sub>
                <add>
                  <pi/>
                  <time/>
                </add>
                <mul>
                  <const value="0.7427194345546417"/>
                  <segment/>
                </mul>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.4661089754538856"/>
                </cos>
              </div>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="0.49499440653429727"/>
      </mul>
    </vertical>
  </genotype>
</population>
