<population size="6">
  <genotype version="1" fitness="189.94428852680528" gait="sidewinding">
    <horizontal>
      <mul>
        <cos>
          <add>
            <segment/>
            <mul>
              <add>
                <pi/>
                <const value="1.6364257035524712"/>
              </add>
              <time/>
            </mul>
          </add>
        </cos>
        <const value="1.1850855878021282"/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <mul>
          <const value="1.5854561795641888"/>
          <add>
            <pi/>
            <sin>
              <time/>
            </sin>
          </add>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="189.91215177399928" gait="sidewinding">
    <horizontal>
      <mul>
        <cos>
          <add>
            <segment/>
            <mul>
              <add>
                <pi/>
                <const value="1.6364257035524712"/>
              </add>
              <time/>
            </mul>
          </add>
        </cos>
        <const value="1.1850855878021282"/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <mul>
          <const value="1.4695420912392372"/>
          <add>
            <pi/>
            <const value="1.324108240061662"/>
          </add>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="189.89460586602547" gait="sidewinding">
    <horizontal>
      <mul>
        <cos>
          <add>
            <segment/>
            <mul>
              <add>
                <pi/>
                <const value="1.6364257035524712"/>
              </add>
              <time/>
            </mul>
          </add>
        </cos>
        <const value="1.1850855878021282"/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <mul>
          <pi/>
          <add>
            <add>
              <adf/>
              <const value="1.0008232577063996"/>
            </add>
            <cos>
              <adf/>
            </cos>
          </add>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="189.54695264397603" gait="sidewinding">
    <horizontal>
      <mul>
        <cos>
          <add>
            <segment/>
            <mul>
              <add>
                <pi/>
                <const value="1.6364257035524712"/>
              </add>
              <time/>
            </mul>
          </add>
        </cos>
        <const value="1.1850855878021282"/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <mul>
          <pi/>
          <add>
            <pi/>
            <sin>
              <mul>
                <add>
                  <const value="1.9970854308228028"/>
                  <const value="1.4967592475601836"/>
                </add>
                <segment/>
              </mul>
            </sin>
          </add>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="189.41739755729597" gait="sidewinding">
    <horizontal>
      <mul>
        <cos>
          <add>
            <segment/>
            <mul>
              <add>
                <pi/>
                <const value="1.6364257035524712"/>
              </add>
              <time/>
            </mul>
          </add>
        </cos>
        <const value="1.1850855878021282"/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <mul>
          <pi/>
          <add>
            <const value="1.7496119765574114"/>
            <cos>
              <adf/>
            </cos>
          </add>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="189.30973696202565" gait="sidewinding">
    <horizontal>
      <mul>
        <cos>
          <add>
            <segment/>
            <mul>
              <add>
                <pi/>
                <const value="1.6364257035524712"/>
              </add>
              <time/>
            </mul>
          </add>
        </cos>
        <const value="1.1850855878021282"/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <mul>
          <const value="1.5854561795641888"/>
          <add>
            <pi/>
            <sin>
              <cos>
                <const value="0.967922975119631"/>
              </cos>
            </sin>
          </add>
        </mul>
      </mul>
    </vertical>
  </genotype>
</population>
