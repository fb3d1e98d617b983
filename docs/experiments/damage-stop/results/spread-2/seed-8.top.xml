<population size="6">
  <genotype version="1" fitness="244.26542513818723" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
          <sub>
            <time/>
            <mul>
              <segment/>
              <const value="0.6702332463831351"/>
            </mul>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf/>
          <pi/>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="244.26542370276832" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
          <sub>
            <time/>
            <mul>
              <segment/>
              <const value="0.6702332463831351"/>
            </mul>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="222.45000447655445" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <const value="0.46383693402546156"/>
          <sub>
            <mul>
              <pi/>
              <time/>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.3353096873468608"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf/>
          <pi/>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="215.97207967463206" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <const value="0.46383693402546156"/>
          <sub>
            <mul>
              <pi/>
              <time/>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.3353096873468608"/>
              </div>
              <sub>
                <time/>
                <const value="1.1136498767201046"/>
              </sub>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf/>
          <pi/>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="208.59876119318233" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <const value="0.46383693402546156"/>
          <sub>
            <mul>
              <pi/>
              <time/>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.3353096873468608"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf/>
          <mul>
            <div>
              <const value="0.09397412811507833"/>
              <segment/>
            </div>
            <segment/>
          </mul>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="206.07745125606962" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <pi/>
            <time/>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.3353096873468608"/>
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
          <adf/>
          <pi/>
        </sub>
      </sin>
    </vertical>
  </genotype>
</population>
