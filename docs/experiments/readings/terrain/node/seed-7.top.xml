<population size="6">
  <genotype version="1" fitness="207.03935949669892" gait="sidewinding">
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
                  <const value="1.6754582011711359"/>
                  <sin>
                    <div>
                      <sin>
                        <pi/>
                      </sin>
                      <segment/>
                    </div>
                  </sin>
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
            <pi/>
          </cos>
          <div>
            <adf/>
            <segment/>
          </div>
        </mul>
        <sub>
          <add>
            <time/>
            <segment/>
          </add>
          <sin>
            <sin>
              <pi/>
            </sin>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="199.50185056138025" gait="sidewinding">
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
                  <const value="1.6829038285056643"/>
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
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="199.27550628834743" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <add>
              <mul>
                <const value="0.5852426829227912"/>
                <sin>
                  <div>
                    <time/>
                    <time/>
                  </div>
                </sin>
              </mul>
              <mul>
                <const value="0.5852426829227912"/>
                <sin>
                  <div>
                    <time/>
                    <time/>
                  </div>
                </sin>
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
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <div>
            <time/>
            <adf/>
          </div>
          <sub>
            <add>
              <time/>
              <segment/>
            </add>
            <sin>
              <time/>
            </sin>
          </sub>
        </mul>
        <sub>
          <adf/>
          <time/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="197.90603962571083" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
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
                  <sin>
                    <pi/>
                  </sin>
                </mul>
              </add>
              <mul>
                <const value="0.7427194345546417"/>
                <segment/>
              </mul>
            </sub>
            <time/>
          </sub>
          <div>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <div>
                <time/>
                <const value="0.4249723533847185"/>
              </div>
            </sub>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <div>
          <pi/>
          <const value="1.6177223749821348"/>
        </div>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="197.5106353044265" gait="sidewinding">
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
                  <const value="1.6754582011711359"/>
                  <sin>
                    <div>
                      <sin>
                        <pi/>
                      </sin>
                      <segment/>
                    </div>
                  </sin>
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
            <pi/>
          </cos>
          <div>
            <adf/>
            <segment/>
          </div>
        </mul>
        <sub>
          <add>
            <time/>
            <segment/>
          </add>
          <sin>
            <sin>
              <const value="1.1887663664173893"/>
            </sin>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="195.10282526623658" gait="sidewinding">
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
                  <sin>
                    <pi/>
                  </sin>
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
          <div>
            <adf/>
            <segment/>
          </div>
        </mul>
        <sub>
          <add>
            <time/>
            <segment/>
          </add>
          <sin>
            <const value="0.5535023910619072"/>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
</population>
