<population size="6">
  <genotype version="1" fitness="75.76650644371209" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <cos>
            <div>
              <pi/>
              <pi/>
            </div>
          </cos>
          <sin>
            <mul>
              <add>
                <sub>
                  <div>
                    <time/>
                    <const value="0.6098456747951388"/>
                  </div>
                  <div>
                    <segment/>
                    <const value="1.8067916485164015"/>
                  </div>
                </sub>
                <add>
                  <time/>
                  <segment/>
                </add>
              </add>
              <add>
                <cos>
                  <mul>
                    <const value="0.0"/>
                    <const value="0.0"/>
                  </mul>
                </cos>
                <cos>
                  <mul>
                    <pi/>
                    <const value="0.0"/>
                  </mul>
                </cos>
              </add>
            </mul>
          </sin>
        </mul>
        <cos>
          <sub>
            <mul>
              <pi/>
              <pi/>
            </mul>
            <const value="0.2446109580546958"/>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.8493791181388616" range="1.4252273129695594" threshold="0.376966103292203"/>
  </genotype>
  <genotype version="1" fitness="75.76650644371209" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <cos>
            <div>
              <pi/>
              <pi/>
            </div>
          </cos>
          <sin>
            <mul>
              <add>
                <sub>
                  <div>
                    <time/>
                    <const value="0.6098456747951388"/>
                  </div>
                  <div>
                    <segment/>
                    <const value="1.8067916485164015"/>
                  </div>
                </sub>
                <add>
                  <time/>
                  <segment/>
                </add>
              </add>
              <add>
                <cos>
                  <mul>
                    <const value="0.0"/>
                    <const value="0.0"/>
                  </mul>
                </cos>
                <cos>
                  <mul>
                    <pi/>
                    <const value="0.0"/>
                  </mul>
                </cos>
              </add>
            </mul>
          </sin>
        </mul>
        <cos>
          <sub>
            <mul>
              <pi/>
              <pi/>
            </mul>
            <const value="0.2446109580546958"/>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.8493791181388616" range="1.4252273129695594" threshold="0.3208190821631165"/>
  </genotype>
  <genotype version="1" fitness="75.76650644371209" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <cos>
            <div>
              <pi/>
              <pi/>
            </div>
          </cos>
          <sin>
            <mul>
              <add>
                <sub>
                  <div>
                    <time/>
                    <const value="0.6098456747951388"/>
                  </div>
                  <div>
                    <segment/>
                    <const value="1.8067916485164015"/>
                  </div>
                </sub>
                <add>
                  <time/>
                  <segment/>
                </add>
              </add>
              <add>
                <cos>
                  <mul>
                    <const value="0.0"/>
                    <const value="0.0"/>
                  </mul>
                </cos>
                <cos>
                  <mul>
                    <pi/>
                    <const value="0.0"/>
                  </mul>
                </cos>
              </add>
            </mul>
          </sin>
        </mul>
        <cos>
          <sub>
            <mul>
              <pi/>
              <pi/>
            </mul>
            <const value="0.2446109580546958"/>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.1378820448084317" range="1.4252273129695594" threshold="0.376966103292203"/>
  </genotype>
  <genotype version="1" fitness="75.76650644371209" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <cos>
            <div>
              <pi/>
              <pi/>
            </div>
          </cos>
          <sin>
            <mul>
              <add>
                <sub>
                  <div>
                    <time/>
                    <const value="0.6098456747951388"/>
                  </div>
                  <div>
                    <segment/>
                    <const value="1.8067916485164015"/>
                  </div>
                </sub>
                <add>
                  <time/>
                  <segment/>
                </add>
              </add>
              <add>
                <cos>
                  <mul>
                    <const value="0.0"/>
                    <const value="0.0"/>
                  </mul>
                </cos>
                <cos>
                  <mul>
                    <pi/>
                    <const value="0.0"/>
                  </mul>
                </cos>
              </add>
            </mul>
          </sin>
        </mul>
        <cos>
          <sub>
            <mul>
              <pi/>
              <pi/>
            </mul>
            <const value="0.2446109580546958"/>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.8493791181388616" range="1.4252273129695594" threshold="0.5852609586711519"/>
  </genotype>
  <genotype version="1" fitness="75.76650644371209" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <cos>
            <div>
              <pi/>
              <pi/>
            </div>
          </cos>
          <sin>
            <mul>
              <add>
                <sub>
                  <div>
                    <time/>
                    <const value="0.6098456747951388"/>
                  </div>
                  <div>
                    <segment/>
                    <const value="1.8067916485164015"/>
                  </div>
                </sub>
                <add>
                  <time/>
                  <segment/>
                </add>
              </add>
              <add>
                <cos>
                  <mul>
                    <const value="0.0"/>
                    <const value="0.0"/>
                  </mul>
                </cos>
                <cos>
                  <mul>
                    <pi/>
                    <const value="0.0"/>
                  </mul>
                </cos>
              </add>
            </mul>
          </sin>
        </mul>
        <cos>
          <sub>
            <mul>
              <pi/>
              <pi/>
            </mul>
            <const value="0.2446109580546958"/>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.1378820448084317" range="1.4252273129695594" threshold="0.13711388471932517"/>
  </genotype>
  <genotype version="1" fitness="75.76650644371209" gait="rolling">
    <horizontal>
      <div>
        <mul>
          <cos>
            <div>
              <pi/>
              <pi/>
            </div>
          </cos>
          <sin>
            <mul>
              <add>
                <sub>
                  <div>
                    <time/>
                    <const value="0.6098456747951388"/>
                  </div>
                  <div>
                    <segment/>
                    <const value="1.8067916485164015"/>
                  </div>
                </sub>
                <add>
                  <time/>
                  <segment/>
                </add>
              </add>
              <add>
                <cos>
                  <mul>
                    <const value="0.0"/>
                    <const value="0.0"/>
                  </mul>
                </cos>
                <cos>
                  <mul>
                    <pi/>
                    <const value="0.0"/>
                  </mul>
                </cos>
              </add>
            </mul>
          </sin>
        </mul>
        <cos>
          <sub>
            <mul>
              <pi/>
              <pi/>
            </mul>
            <const value="0.2446109580546958"/>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.8493791181388616" range="1.6645296640243157" threshold="0.376966103292203"/>
  </genotype>
</population>
