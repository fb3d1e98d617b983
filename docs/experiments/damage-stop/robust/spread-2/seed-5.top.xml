<population size="6">
  <genotype version="1" fitness="275.2723709245811" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <pi/>
            <time/>
          </mul>
          <sub>
            <mul>
              <sub>
                <pi/>
                <const value="1.8972155153142285"/>
              </sub>
              <div>
                <cos>
                  <sub>
                    <const value="1.5315894139513773"/>
                    <segment/>
                  </sub>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.7306323622997986"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="275.2723709245811" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <pi/>
                <const value="1.8972155153142285"/>
              </sub>
              <div>
                <cos>
                  <sub>
                    <const value="1.5315894139513773"/>
                    <segment/>
                  </sub>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.7306323622997986"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="269.297561903867" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <pi/>
                <const value="1.8972155153142285"/>
              </sub>
              <div>
                <pi/>
                <pi/>
              </div>
            </mul>
            <sub>
              <mul>
                <sub>
                  <pi/>
                  <const value="1.8972155153142285"/>
                </sub>
                <div>
                  <cos>
                    <const value="1.3532737594188071"/>
                  </cos>
                  <pi/>
                </div>
              </mul>
              <sub>
                <div>
                  <segment/>
                  <const value="1.7306323622997986"/>
                </div>
                <sub>
                  <sub>
                    <div>
                      <const value="1.8551908039855434"/>
                      <const value="1.3353096873468608"/>
                    </div>
                    <sub>
                      <pi/>
                      <const value="1.8972155153142285"/>
                    </sub>
                  </sub>
                  <time/>
                </sub>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="257.8058801225592" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <pi/>
            <time/>
          </mul>
          <sub>
            <mul>
              <sub>
                <pi/>
                <const value="1.8972155153142285"/>
              </sub>
              <div>
                <pi/>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.7306323622997986"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="257.8058801225592" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <pi/>
                <const value="1.8972155153142285"/>
              </sub>
              <div>
                <pi/>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.7306323622997986"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="257.25099938365753" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <mul>
            <time/>
            <pi/>
          </mul>
          <sub>
            <mul>
              <sub>
                <pi/>
                <const value="1.8972155153142285"/>
              </sub>
              <div>
                <cos>
                  <const value="1.3532737594188071"/>
                </cos>
                <pi/>
              </div>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.7306323622997986"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
