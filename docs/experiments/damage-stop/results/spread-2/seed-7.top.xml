<population size="6">
  <genotype version="1" fitness="209.13163893456166" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <mul>
                  <pi/>
                  <mul>
                    <time/>
                    <const value="1.7996308579690568"/>
                  </mul>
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
                <const value="1.3532737594188071"/>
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
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.5012203620113118"/>
          </cos>
          <adf/>
        </mul>
        <sub>
          <pi/>
          <sin>
            <sub>
              <add>
                <time/>
                <segment/>
              </add>
              <sin>
                <sub>
                  <add>
                    <time/>
                    <segment/>
                  </add>
                  <sin>
                    <sub>
                      <add>
                        <cos>
                          <const value="0.5012203620113118"/>
                        </cos>
                        <cos>
                          <const value="0.5012203620113118"/>
                        </cos>
                      </add>
                      <adf/>
                    </sub>
                  </sin>
                </sub>
              </sin>
            </sub>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="207.5062966476554" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <mul>
                  <pi/>
                  <mul>
                    <time/>
                    <const value="1.7996308579690568"/>
                  </mul>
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
                <const value="1.3532737594188071"/>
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
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.5012203620113118"/>
          </cos>
          <adf/>
        </mul>
        <sub>
          <pi/>
          <sin>
            <const value="0.415508615846099"/>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="207.20990776245978" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <mul>
                  <pi/>
                  <mul>
                    <time/>
                    <const value="1.7996308579690568"/>
                  </mul>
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
                <const value="1.3532737594188071"/>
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
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.5012203620113118"/>
          </cos>
          <adf/>
        </mul>
        <sub>
          <pi/>
          <sin>
            <sub>
              <add>
                <time/>
                <segment/>
              </add>
              <sin>
                <segment/>
              </sin>
            </sub>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="207.2099077624547" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <mul>
                  <pi/>
                  <mul>
                    <time/>
                    <const value="1.7996308579690568"/>
                  </mul>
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
                <const value="1.3532737594188071"/>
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
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.5012203620113118"/>
          </cos>
          <adf/>
        </mul>
        <sub>
          <pi/>
          <sin>
            <sub>
              <add>
                <time/>
                <segment/>
              </add>
              <sin>
                <sub>
                  <add>
                    <segment/>
                    <time/>
                  </add>
                  <time/>
                </sub>
              </sin>
            </sub>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="201.43466394206732" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <mul>
                  <pi/>
                  <mul>
                    <time/>
                    <const value="1.7996308579690568"/>
                  </mul>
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
                <const value="1.3532737594188071"/>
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
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <adf/>
        </mul>
        <sub>
          <pi/>
          <sin>
            <sub>
              <add>
                <const value="0.6009788721335501"/>
                <time/>
              </add>
              <sin>
                <sub>
                  <add>
                    <cos>
                      <const value="0.5012203620113118"/>
                    </cos>
                    <cos>
                      <time/>
                    </cos>
                  </add>
                  <adf/>
                </sub>
              </sin>
            </sub>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="200.86807368215418" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <mul>
                  <pi/>
                  <mul>
                    <time/>
                    <const value="1.7996308579690568"/>
                  </mul>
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
                <const value="1.3532737594188071"/>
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
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <cos>
            <const value="0.1803816918861585"/>
          </cos>
          <adf/>
        </mul>
        <sub>
          <pi/>
          <sin>
            <sub>
              <add>
                <time/>
                <segment/>
              </add>
              <sin>
                <sub>
                  <add>
                    <cos>
                      <const value="0.5012203620113118"/>
                    </cos>
                    <cos>
                      <pi/>
                    </cos>
                  </add>
                  <adf/>
                </sub>
              </sin>
            </sub>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
</population>
