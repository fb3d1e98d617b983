<population size="6">
  <genotype version="1" fitness="220.35288836563427" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
          <sub>
            <mul>
              <const value="1.682813784291777"/>
              <time/>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.782254574746251"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </sin>
        <sub>
          <sub>
            <add>
              <mul>
                <pi/>
                <mul>
                  <time/>
                  <const value="1.682813784291777"/>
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
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <div>
                <segment/>
                <const value="1.3532737594188071"/>
              </div>
            </sub>
            <div>
              <segment/>
              <const value="1.782254574746251"/>
            </div>
          </sub>
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <adf/>
          <const value="1.0013684946431638"/>
        </add>
        <sin>
          <sub>
            <adf/>
            <pi/>
          </sub>
        </sin>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="220.2088864046981" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <const value="1.9581104448851177"/>
            <time/>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.782254574746251"/>
            </div>
            <sub>
              <time/>
              <const value="1.8972155153142285"/>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <sin>
            <sub>
              <adf/>
              <pi/>
            </sub>
          </sin>
          <pi/>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="213.55902833869052" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
          <sub>
            <mul>
              <const value="1.682813784291777"/>
              <time/>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.782254574746251"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </sin>
        <sub>
          <sub>
            <add>
              <segment/>
              <time/>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <sub>
            <sub>
              <sub>
                <div>
                  <segment/>
                  <const value="1.3532737594188071"/>
                </div>
                <sub>
                  <time/>
                  <const value="1.8972155153142285"/>
                </sub>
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
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <adf/>
          <const value="1.0013684946431638"/>
        </add>
        <sin>
          <sub>
            <adf/>
            <mul>
              <adf/>
              <pi/>
            </mul>
          </sub>
        </sin>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="212.03830993407522" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
          <sub>
            <mul>
              <const value="1.682813784291777"/>
              <time/>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.782254574746251"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </sin>
        <sub>
          <sub>
            <add>
              <segment/>
              <time/>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <sub>
            <sub>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
              <div>
                <time/>
                <cos>
                  <const value="1.9581104448851177"/>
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
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <adf/>
          <const value="1.0013684946431638"/>
        </add>
        <sin>
          <sub>
            <sub>
              <add>
                <time/>
                <segment/>
              </add>
              <sin>
                <sub>
                  <sin>
                    <sub>
                      <adf/>
                      <pi/>
                    </sub>
                  </sin>
                  <pi/>
                </sub>
              </sin>
            </sub>
            <cos>
              <const value="0.5012203620113118"/>
            </cos>
          </sub>
        </sin>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="205.34520937757918" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
          <sub>
            <mul>
              <const value="1.682813784291777"/>
              <time/>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.782254574746251"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </sin>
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
              <time/>
              <pi/>
            </mul>
          </sub>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <div>
                <time/>
                <mul>
                  <time/>
                  <pi/>
                </mul>
              </div>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <add>
            <sin>
              <sub>
                <segment/>
                <segment/>
              </sub>
            </sin>
            <sub>
              <adf/>
              <pi/>
            </sub>
          </add>
          <segment/>
        </add>
        <sin>
          <sub>
            <add>
              <adf/>
              <const value="1.0013684946431638"/>
            </add>
            <sin>
              <sub>
                <adf/>
                <pi/>
              </sub>
            </sin>
          </sub>
        </sin>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="203.1481452295604" gait="tumbling">
    <horizontal>
      <mul>
        <sin>
          <sub>
            <mul>
              <const value="1.682813784291777"/>
              <time/>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.782254574746251"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </sin>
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
              <time/>
              <pi/>
            </mul>
          </sub>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <div>
                <time/>
                <mul>
                  <const value="0.7427194345546417"/>
                  <segment/>
                </mul>
              </div>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <add>
            <sin>
              <sub>
                <segment/>
                <segment/>
              </sub>
            </sin>
            <sub>
              <adf/>
              <pi/>
            </sub>
          </add>
          <segment/>
        </add>
        <sin>
          <segment/>
        </sin>
      </sub>
    </vertical>
  </genotype>
</population>
