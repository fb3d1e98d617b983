<population size="6">
  <genotype version="1" fitness="72.19377909792415" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <cos>
              <sub>
                <sin>
                  <pi/>
                </sin>
                <sin>
                  <pi/>
                </sin>
              </sub>
            </cos>
            <cos>
              <const value="0.7223444993575918"/>
            </cos>
          </add>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <pi/>
          </cos>
          <add>
            <const value="0.7973922708885579"/>
            <const value="1.7282161393285478"/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.843383053932769" range="1.859151755151737" threshold="0.3740286009717945"/>
  </genotype>
  <genotype version="1" fitness="72.19377909792415" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
          <add>
            <cos>
              <sub>
                <sin>
                  <pi/>
                </sin>
                <sin>
                  <pi/>
                </sin>
              </sub>
            </cos>
            <cos>
              <const value="0.7223444993575918"/>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <pi/>
          </cos>
          <add>
            <const value="0.7973922708885579"/>
            <const value="1.7282161393285478"/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.360364172494081" range="0.7496349082735461" threshold="0.35858500875027394"/>
  </genotype>
  <genotype version="1" fitness="72.19377909792415" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
          <add>
            <cos>
              <sub>
                <sin>
                  <pi/>
                </sin>
                <sin>
                  <pi/>
                </sin>
              </sub>
            </cos>
            <cos>
              <const value="0.7223444993575918"/>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <pi/>
          </cos>
          <add>
            <const value="0.7973922708885579"/>
            <const value="1.7282161393285478"/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.360364172494081" range="1.2152294171917728" threshold="0.08079186512283937"/>
  </genotype>
  <genotype version="1" fitness="72.19377909792415" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <cos>
              <sub>
                <sin>
                  <pi/>
                </sin>
                <sin>
                  <pi/>
                </sin>
              </sub>
            </cos>
            <cos>
              <const value="0.7223444993575918"/>
            </cos>
          </add>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <pi/>
          </cos>
          <add>
            <const value="0.7973922708885579"/>
            <const value="1.7282161393285478"/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.843383053932769" range="0.5534401801600393" threshold="0.5566338433127919"/>
  </genotype>
  <genotype version="1" fitness="72.19377909792415" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
          <add>
            <cos>
              <sub>
                <sin>
                  <pi/>
                </sin>
                <sin>
                  <pi/>
                </sin>
              </sub>
            </cos>
            <cos>
              <const value="0.7223444993575918"/>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <pi/>
          </cos>
          <add>
            <const value="0.7973922708885579"/>
            <const value="1.7282161393285478"/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.14650483284191673" range="0.6763465532644192" threshold="0.32404681536364655"/>
  </genotype>
  <genotype version="1" fitness="72.19377909792415" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <cos>
              <sub>
                <sin>
                  <pi/>
                </sin>
                <sin>
                  <pi/>
                </sin>
              </sub>
            </cos>
            <cos>
              <const value="0.7223444993575918"/>
            </cos>
          </add>
          <add>
            <div>
              <segment/>
              <const value="1.8067916485164015"/>
            </div>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <pi/>
          </cos>
          <add>
            <const value="0.7973922708885579"/>
            <const value="1.7282161393285478"/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.5408274706369134" range="0.7496349082735461" threshold="0.2432498542883489"/>
  </genotype>
</population>
