<population size="6">
  <genotype version="1" fitness="142.01618864732254" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <const value="0.8222670566925059"/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <div>
                        <const value="0.24786702761399715"/>
                        <segment/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <cos>
                <sub>
                  <add>
                    <const value="1.447360879033328"/>
                    <segment/>
                  </add>
                  <div>
                    <const value="1.4159596372639005"/>
                    <const value="1.8399068597408592"/>
                  </div>
                </sub>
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
              <cos>
                <const value="0.6199731037606657"/>
              </cos>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="141.43414982486104" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <const value="0.8222670566925059"/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <div>
                        <const value="0.24786702761399715"/>
                        <segment/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <cos>
                <sub>
                  <add>
                    <const value="0.040963520728220626"/>
                    <segment/>
                  </add>
                  <div>
                    <const value="1.4159596372639005"/>
                    <const value="0.8210362094344625"/>
                  </div>
                </sub>
              </cos>
              <div>
                <const value="1.4159596372639005"/>
                <const value="1.9712122144631017"/>
              </div>
            </sub>
          </cos>
          <sub>
            <add>
              <const value="0.040963520728220626"/>
              <segment/>
            </add>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="141.25271442983458" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <const value="0.8222670566925059"/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <div>
                        <const value="0.24786702761399715"/>
                        <segment/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <cos>
                <sub>
                  <add>
                    <const value="0.040963520728220626"/>
                    <segment/>
                  </add>
                  <div>
                    <const value="1.4159596372639005"/>
                    <const value="0.8210362094344625"/>
                  </div>
                </sub>
              </cos>
              <div>
                <const value="1.4159596372639005"/>
                <const value="1.9712122144631017"/>
              </div>
            </sub>
          </cos>
          <sub>
            <add>
              <const value="0.040963520728220626"/>
              <segment/>
            </add>
            <div>
              <const value="1.4159596372639005"/>
              <const value="0.8210362094344625"/>
            </div>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="138.6323438068972" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <const value="0.8222670566925059"/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <div>
                        <const value="0.24786702761399715"/>
                        <segment/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <cos>
              <cos>
                <const value="0.3604947252174222"/>
              </cos>
            </cos>
          </cos>
          <sub>
            <div>
              <sin>
                <mul>
                  <adf/>
                  <pi/>
                </mul>
              </sin>
              <mul>
                <pi/>
                <pi/>
              </mul>
            </div>
            <mul>
              <pi/>
              <pi/>
            </mul>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="138.6323438068972" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <const value="0.8222670566925059"/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <div>
                        <const value="0.24786702761399715"/>
                        <segment/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <cos>
                <sub>
                  <add>
                    <const value="0.040963520728220626"/>
                    <segment/>
                  </add>
                  <div>
                    <const value="1.4159596372639005"/>
                    <const value="0.8210362094344625"/>
                  </div>
                </sub>
              </cos>
              <div>
                <const value="1.4159596372639005"/>
                <const value="1.9712122144631017"/>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="0.6243693716398335"/>
              <const value="1.9712122144631017"/>
            </div>
            <mul>
              <pi/>
              <pi/>
            </mul>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="138.6323438068972" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <const value="0.8222670566925059"/>
                  <add>
                    <time/>
                    <add>
                      <segment/>
                      <div>
                        <const value="0.24786702761399715"/>
                        <segment/>
                      </div>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <cos>
            <sub>
              <cos>
                <sub>
                  <add>
                    <const value="0.040963520728220626"/>
                    <segment/>
                  </add>
                  <div>
                    <const value="1.4159596372639005"/>
                    <const value="0.8210362094344625"/>
                  </div>
                </sub>
              </cos>
              <div>
                <sin>
                  <mul>
                    <adf/>
                    <pi/>
                  </mul>
                </sin>
                <mul>
                  <cos>
                    <const value="1.3209380037964829"/>
                  </cos>
                  <pi/>
                </mul>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <sin>
                <mul>
                  <adf/>
                  <pi/>
                </mul>
              </sin>
              <mul>
                <cos>
                  <const value="1.3209380037964829"/>
                </cos>
                <pi/>
              </mul>
            </div>
            <mul>
              <pi/>
              <pi/>
            </mul>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
