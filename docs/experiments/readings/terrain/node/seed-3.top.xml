<population size="6">
  <genotype version="1" fitness="209.38161315474755" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <sub>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <mul>
                <time/>
                <const value="1.2090613770409984"/>
              </mul>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <cos>
              <const value="1.1961570131872994"/>
            </cos>
            <pi/>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <const value="0.8690277243609388"/>
        </cos>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="204.54324582443562" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <time/>
                <segment/>
              </add>
              <sub>
                <sub>
                  <sub>
                    <pi/>
                    <time/>
                  </sub>
                  <time/>
                </sub>
                <time/>
              </sub>
            </sub>
            <segment/>
          </sub>
          <sub>
            <add>
              <pi/>
              <mul>
                <const value="0.26299642443485705"/>
                <segment/>
              </mul>
            </add>
            <segment/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="203.712350344064" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <sub>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <mul>
                <const value="0.26299642443485705"/>
                <segment/>
              </mul>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <pi/>
            <pi/>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <pi/>
        </cos>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="197.27073179337103" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <sub>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <mul>
                <time/>
                <const value="1.2090613770409984"/>
              </mul>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <cos>
              <const value="1.1961570131872994"/>
            </cos>
            <pi/>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <const value="0.1803816918861585"/>
        </cos>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="196.54647301798414" gait="sidewinding">
    <horizontal>
      <cos>
        <add>
          <sub>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <mul>
                <time/>
                <const value="1.2090613770409984"/>
              </mul>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <cos>
              <const value="1.1961570131872994"/>
            </cos>
            <pi/>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <const value="0.5627048565475326"/>
        </cos>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="193.4104678813081" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <add>
                <time/>
                <segment/>
              </add>
              <sub>
                <sub>
                  <sub>
                    <pi/>
                    <time/>
                  </sub>
                  <time/>
                </sub>
                <time/>
              </sub>
            </sub>
            <segment/>
          </sub>
          <sub>
            <add>
              <pi/>
              <mul>
                <const value="0.26299642443485705"/>
                <segment/>
              </mul>
            </add>
            <segment/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.5940148631275264"/>
        <div>
          <adf/>
          <const value="0.15293148998272743"/>
        </div>
      </mul>
    </vertical>
  </genotype>
</population>
