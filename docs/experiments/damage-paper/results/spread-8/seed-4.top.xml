<population size="6">
  <genotype version="1" fitness="79.66435493823074" gait="rolling">
    <horizontal>
      <mul>
        <sin>
          <mul>
            <cos>
              <const value="0.8878590428552087"/>
            </cos>
            <add>
              <pi/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <add>
                        <time/>
                        <add>
                          <add>
                            <time/>
                            <pi/>
                          </add>
                          <mul>
                            <pi/>
                            <time/>
                          </mul>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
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
        <const value="1.7321362775153086"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="64.89520064865789" gait="rolling">
    <horizontal>
      <mul>
        <sin>
          <mul>
            <cos>
              <const value="0.8878590428552087"/>
            </cos>
            <add>
              <pi/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <add>
                        <time/>
                        <add>
                          <add>
                            <time/>
                            <pi/>
                          </add>
                          <mul>
                            <pi/>
                            <time/>
                          </mul>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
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
        <add>
          <cos>
            <const value="1.3209380037964829"/>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <const value="1.4159596372639005"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="60.89701504072844" gait="rolling">
    <horizontal>
      <sin>
        <add>
          <time/>
          <add>
            <time/>
            <add>
              <time/>
              <pi/>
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
              <add>
                <const value="0.21628137183782292"/>
                <segment/>
              </add>
              <div>
                <add>
                  <cos>
                    <time/>
                  </cos>
                  <sub>
                    <div>
                      <const value="1.4159596372639005"/>
                      <const value="1.0013684946431638"/>
                    </div>
                    <cos>
                      <const value="1.3209380037964829"/>
                    </cos>
                  </sub>
                </add>
                <adf/>
              </div>
            </sub>
          </cos>
          <sub>
            <div>
              <const value="1.4159596372639005"/>
              <const value="1.0013684946431638"/>
            </div>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="59.366204038910745" gait="rolling">
    <horizontal>
      <mul>
        <sin>
          <mul>
            <cos>
              <const value="0.8878590428552087"/>
            </cos>
            <add>
              <pi/>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <div>
                      <pi/>
                      <const value="1.7622179554281951"/>
                    </div>
                    <add>
                      <time/>
                      <add>
                        <time/>
                        <add>
                          <add>
                            <time/>
                            <pi/>
                          </add>
                          <mul>
                            <pi/>
                            <time/>
                          </mul>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </add>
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
        <const value="1.7321362775153086"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="58.4556388908428" gait="rolling">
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
                  <cos>
                    <const value="0.6065799431736008"/>
                  </cos>
                  <pi/>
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
                <cos>
                  <cos>
                    <cos>
                      <time/>
                    </cos>
                  </cos>
                </cos>
              </cos>
              <div>
                <add>
                  <cos>
                    <sub>
                      <cos>
                        <cos>
                          <const value="1.3209380037964829"/>
                        </cos>
                      </cos>
                      <div>
                        <add>
                          <time/>
                          <pi/>
                        </add>
                        <mul>
                          <const value="0.9099081895602621"/>
                          <adf/>
                        </mul>
                      </div>
                    </sub>
                  </cos>
                  <sub>
                    <const value="1.447360879033328"/>
                    <cos>
                      <const value="1.3209380037964829"/>
                    </cos>
                  </sub>
                </add>
                <adf/>
              </div>
            </sub>
          </cos>
          <sub>
            <const value="1.447360879033328"/>
            <cos>
              <const value="1.3209380037964829"/>
            </cos>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="54.606353254661435" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <cos>
              <const value="1.8069208662972986"/>
            </cos>
            <sub>
              <div>
                <time/>
                <cos>
                  <const value="1.4661089754538856"/>
                </cos>
              </div>
              <segment/>
            </sub>
          </add>
          <mul>
            <mul>
              <const value="1.3532737594188071"/>
              <const value="0.7849044978529081"/>
            </mul>
            <div>
              <sub>
                <cos>
                  <add>
                    <mul>
                      <pi/>
                      <sin>
                        <const value="0.9546723579888787"/>
                      </sin>
                    </mul>
                    <sub>
                      <div>
                        <time/>
                        <cos>
                          <const value="1.4661089754538856"/>
                        </cos>
                      </div>
                      <segment/>
                    </sub>
                  </add>
                </cos>
                <segment/>
              </sub>
              <add>
                <time/>
                <add>
                  <time/>
                  <add>
                    <time/>
                    <add>
                      <time/>
                      <add>
                        <time/>
                        <add>
                          <time/>
                          <add>
                            <time/>
                            <add>
                              <segment/>
                              <time/>
                            </add>
                          </add>
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
              </add>
            </div>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.7321362775153086"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
