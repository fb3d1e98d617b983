<population size="6">
  <genotype version="1" fitness="140.89744684707017" gait="sidewinding">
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
            <const value="1.3209380037964829"/>
          </cos>
          <cos>
            <pi/>
          </cos>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="140.38401566856172" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <div>
            <sub>
              <add>
                <segment/>
                <div>
                  <const value="0.24786702761399715"/>
                  <segment/>
                </div>
              </add>
              <cos>
                <const value="1.0641609032271508"/>
              </cos>
            </sub>
            <sin>
              <pi/>
            </sin>
          </div>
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
                        <const value="0.8222670566925059"/>
                        <segment/>
                      </add>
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
      <sub>
        <sin>
          <add>
            <cos>
              <sub>
                <const value="1.447360879033328"/>
                <cos>
                  <const value="0.5012203620113118"/>
                </cos>
              </sub>
            </cos>
            <sub>
              <const value="1.447360879033328"/>
              <cos>
                <const value="1.3209380037964829"/>
              </cos>
            </sub>
          </add>
        </sin>
        <mul>
          <pi/>
          <adf/>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="139.48036718464556" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <div>
            <sub>
              <add>
                <pi/>
                <segment/>
              </add>
              <cos>
                <const value="1.0641609032271508"/>
              </cos>
            </sub>
            <sin>
              <pi/>
            </sin>
          </div>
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
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sin>
          <add>
            <cos>
              <sub>
                <const value="1.447360879033328"/>
                <cos>
                  <const value="0.5012203620113118"/>
                </cos>
              </sub>
            </cos>
            <sub>
              <const value="1.447360879033328"/>
              <cos>
                <const value="1.3209380037964829"/>
              </cos>
            </sub>
          </add>
        </sin>
        <mul>
          <pi/>
          <adf/>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="139.47862095668097" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <div>
            <sub>
              <add>
                <pi/>
                <segment/>
              </add>
              <cos>
                <const value="1.0641609032271508"/>
              </cos>
            </sub>
            <sin>
              <pi/>
            </sin>
          </div>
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
                        <const value="0.8222670566925059"/>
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
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sin>
          <add>
            <cos>
              <sub>
                <const value="1.447360879033328"/>
                <cos>
                  <const value="0.5012203620113118"/>
                </cos>
              </sub>
            </cos>
            <sub>
              <const value="1.447360879033328"/>
              <cos>
                <const value="1.3209380037964829"/>
              </cos>
            </sub>
          </add>
        </sin>
        <mul>
          <pi/>
          <adf/>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="139.47862095668097" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <div>
            <sub>
              <add>
                <segment/>
                <div>
                  <const value="0.24786702761399715"/>
                  <segment/>
                </div>
              </add>
              <cos>
                <const value="1.0641609032271508"/>
              </cos>
            </sub>
            <sin>
              <pi/>
            </sin>
          </div>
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
                        <const value="0.8222670566925059"/>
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
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sin>
          <add>
            <cos>
              <sub>
                <const value="1.447360879033328"/>
                <cos>
                  <const value="0.5012203620113118"/>
                </cos>
              </sub>
            </cos>
            <sub>
              <const value="1.447360879033328"/>
              <cos>
                <const value="1.3209380037964829"/>
              </cos>
            </sub>
          </add>
        </sin>
        <mul>
          <pi/>
          <adf/>
        </mul>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="139.36824376405144" gait="sidewinding">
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
                <cos>
                  <cos>
                    <pi/>
                  </cos>
                </cos>
              </cos>
              <div>
                <const value="1.9712122144631017"/>
                <const value="0.8265097248278843"/>
              </div>
            </sub>
          </cos>
          <sub>
            <cos>
              <sub>
                <cos>
                  <const value="0.5079485202889085"/>
                </cos>
                <div>
                  <add>
                    <cos>
                      <sub>
                        <const value="1.447360879033328"/>
                        <cos>
                          <const value="1.7321362775153086"/>
                        </cos>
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
            <div>
              <const value="1.3209380037964829"/>
              <const value="0.8265097248278843"/>
            </div>
          </sub>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
