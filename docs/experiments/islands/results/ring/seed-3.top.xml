<population size="6">
  <genotype version="1" fitness="220.98201632042932" gait="sidewinding">
    <horizontal>
      <sin>
        <sin>
          <add>
            <mul>
              <div>
                <const value="1.3649511622613621"/>
                <segment/>
              </div>
              <div>
                <segment/>
                <segment/>
              </div>
            </mul>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <add>
                <mul>
                  <time/>
                  <pi/>
                </mul>
                <add>
                  <const value="0.7562836424329102"/>
                  <segment/>
                </add>
              </add>
            </add>
          </add>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.814882473678637"/>
        <mul>
          <const value="1.746532977574156"/>
          <adf/>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="217.7037631240116" gait="sidewinding">
    <horizontal>
      <sin>
        <sin>
          <sin>
            <add>
              <mul>
                <div>
                  <const value="1.3649511622613621"/>
                  <segment/>
                </div>
                <div>
                  <segment/>
                  <segment/>
                </div>
              </mul>
              <add>
                <mul>
                  <time/>
                  <pi/>
                </mul>
                <add>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <add>
                    <const value="0.7562836424329102"/>
                    <segment/>
                  </add>
                </add>
              </add>
            </add>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.814882473678637"/>
        <mul>
          <const value="1.746532977574156"/>
          <adf/>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="215.4727936148456" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <div>
              <const value="1.3649511622613621"/>
              <segment/>
            </div>
            <div>
              <segment/>
              <segment/>
            </div>
          </mul>
          <add>
            <mul>
              <time/>
              <const value="1.601927901150957"/>
            </mul>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <add>
                <mul>
                  <const value="1.4182845302892328"/>
                  <time/>
                </mul>
                <add>
                  <const value="0.7562836424329102"/>
                  <segment/>
                </add>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.8039336255652274"/>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="205.3208068616427" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <div>
              <const value="1.3649511622613621"/>
              <segment/>
            </div>
            <div>
              <segment/>
              <segment/>
            </div>
          </mul>
          <add>
            <mul>
              <time/>
              <const value="1.601927901150957"/>
            </mul>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <add>
                <const value="0.7562836424329102"/>
                <segment/>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.814882473678637"/>
        <mul>
          <adf/>
          <const value="1.057795879366886"/>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="204.409276057812" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <div>
              <const value="1.3649511622613621"/>
              <segment/>
            </div>
            <div>
              <segment/>
              <segment/>
            </div>
          </mul>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <add>
              <mul>
                <time/>
                <const value="1.601927901150957"/>
              </mul>
              <add>
                <const value="0.7562836424329102"/>
                <segment/>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.8372129503218941"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="204.40927601985257" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <mul>
            <div>
              <const value="1.3649511622613621"/>
              <segment/>
            </div>
            <div>
              <segment/>
              <segment/>
            </div>
          </mul>
          <add>
            <mul>
              <time/>
              <const value="1.601927901150957"/>
            </mul>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <add>
                <const value="0.7562836424329102"/>
                <segment/>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.8372129503218941"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
