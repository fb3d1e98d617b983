<population size="6">
  <genotype version="1" fitness="84.46865398028844" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <add>
            <sub>
              <div>
                <time/>
                <cos>
                  <const value="1.4661089754538856"/>
                </cos>
              </div>
              <segment/>
            </sub>
            <sub>
              <segment/>
              <pi/>
            </sub>
          </add>
          <mul>
            <mul>
              <pi/>
              <const value="1.9582051815939188"/>
            </mul>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <cos>
            <sub>
              <cos>
                <cos>
                  <const value="0.5012203620113118"/>
                </cos>
              </cos>
              <div>
                <const value="1.9712122144631017"/>
                <const value="1.9712122144631017"/>
              </div>
            </sub>
          </cos>
          <sub>
            <cos>
              <cos>
                <const value="1.3597510235346972"/>
              </cos>
            </cos>
            <div>
              <const value="1.4159596372639005"/>
              <const value="1.9712122144631017"/>
            </div>
          </sub>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="82.25073427699009" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <add>
            <sub>
              <div>
                <time/>
                <cos>
                  <const value="1.4661089754538856"/>
                </cos>
              </div>
              <add>
                <add>
                  <const value="1.51497951633829"/>
                  <pi/>
                </add>
                <segment/>
              </add>
            </sub>
            <sub>
              <segment/>
              <pi/>
            </sub>
          </add>
          <mul>
            <mul>
              <pi/>
              <const value="1.9582051815939188"/>
            </mul>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <cos>
            <sub>
              <cos>
                <const value="1.3597510235346972"/>
              </cos>
              <div>
                <const value="1.4159596372639005"/>
                <const value="1.9712122144631017"/>
              </div>
            </sub>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <sub>
                <cos>
                  <cos>
                    <const value="1.3597510235346972"/>
                  </cos>
                </cos>
                <div>
                  <adf/>
                  <adf/>
                </div>
              </sub>
            </cos>
          </sub>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="82.02113731679295" gait="rolling">
    <horizontal>
      <mul>
        <sin>
          <mul>
            <const value="0.974058562962743"/>
            <sub>
              <sub>
                <sub>
                  <sub>
                    <sub>
                      <sub>
                        <const value="1.5000319533133477"/>
                        <time/>
                      </sub>
                      <time/>
                    </sub>
                    <time/>
                  </sub>
                  <time/>
                </sub>
                <time/>
              </sub>
              <time/>
            </sub>
          </mul>
        </sin>
        <mul>
          <div>
            <const value="1.4370166595814393"/>
            <mul>
              <pi/>
              <segment/>
            </mul>
          </div>
          <segment/>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.7242359698152563"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="79.97379122517059" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <add>
            <sub>
              <div>
                <time/>
                <cos>
                  <const value="1.4661089754538856"/>
                </cos>
              </div>
              <segment/>
            </sub>
            <sub>
              <segment/>
              <pi/>
            </sub>
          </add>
          <mul>
            <mul>
              <pi/>
              <const value="1.9582051815939188"/>
            </mul>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <add>
          <cos>
            <sub>
              <cos>
                <const value="1.3597510235346972"/>
              </cos>
              <div>
                <const value="1.4159596372639005"/>
                <const value="1.9712122144631017"/>
              </div>
            </sub>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <sub>
                <cos>
                  <cos>
                    <const value="1.3597510235346972"/>
                  </cos>
                </cos>
                <div>
                  <adf/>
                  <adf/>
                </div>
              </sub>
            </cos>
          </sub>
        </add>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="79.24535332512437" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <add>
            <sub>
              <div>
                <time/>
                <cos>
                  <const value="1.4661089754538856"/>
                </cos>
              </div>
              <segment/>
            </sub>
            <sub>
              <segment/>
              <pi/>
            </sub>
          </add>
          <mul>
            <mul>
              <pi/>
              <const value="1.9582051815939188"/>
            </mul>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="78.92109715190567" gait="rolling">
    <horizontal>
      <cos>
        <sub>
          <add>
            <sub>
              <div>
                <time/>
                <cos>
                  <const value="1.4661089754538856"/>
                </cos>
              </div>
              <segment/>
            </sub>
            <sub>
              <segment/>
              <pi/>
            </sub>
          </add>
          <mul>
            <mul>
              <pi/>
              <const value="1.9582051815939188"/>
            </mul>
            <add>
              <time/>
              <segment/>
            </add>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <cos>
            <sin>
              <segment/>
            </sin>
          </cos>
          <pi/>
        </sub>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
