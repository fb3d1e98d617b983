<population size="6">
  <genotype version="1" fitness="71.50534202921631" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </cos>
        <cos>
          <mul>
            <add>
              <const value="1.664521769695758"/>
              <lrf/>
            </add>
            <cos>
              <const value="1.732386598066008"/>
            </cos>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.7867743294437302"/>
        <mul>
          <adf/>
          <const value="1.0465224725067355"/>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="0.19644166527847484" range="0.906199947301896" threshold="0.6856299920523576"/>
  </genotype>
  <genotype version="1" fitness="68.02404323434135" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <lrf/>
        </cos>
        <mul>
          <cos>
            <mul>
              <lrf/>
              <const value="0.0"/>
            </mul>
          </cos>
          <div>
            <sin>
              <add>
                <add>
                  <time/>
                  <segment/>
                </add>
                <mul>
                  <time/>
                  <pi/>
                </mul>
              </add>
            </sin>
            <cos>
              <add>
                <sin>
                  <time/>
                </sin>
                <div>
                  <sin>
                    <sub>
                      <pi/>
                      <pi/>
                    </sub>
                  </sin>
                  <segment/>
                </div>
              </add>
            </cos>
          </div>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="1.5102825973257148" range="1.6707657059905365" threshold="0.6856299920523576"/>
  </genotype>
  <genotype version="1" fitness="68.02404323434135" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <lrf/>
        </cos>
        <mul>
          <cos>
            <mul>
              <const value="1.3532737594188071"/>
              <const value="0.0"/>
            </mul>
          </cos>
          <div>
            <sin>
              <add>
                <add>
                  <time/>
                  <segment/>
                </add>
                <mul>
                  <time/>
                  <pi/>
                </mul>
              </add>
            </sin>
            <cos>
              <add>
                <sin>
                  <time/>
                </sin>
                <div>
                  <sin>
                    <sub>
                      <pi/>
                      <pi/>
                    </sub>
                  </sin>
                  <segment/>
                </div>
              </add>
            </cos>
          </div>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="1.5102825973257148" range="1.6707657059905365" threshold="0.6856299920523576"/>
  </genotype>
  <genotype version="1" fitness="68.02404323434135" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <lrf/>
        </cos>
        <mul>
          <cos>
            <mul>
              <time/>
              <const value="0.0"/>
            </mul>
          </cos>
          <div>
            <sin>
              <add>
                <add>
                  <time/>
                  <segment/>
                </add>
                <mul>
                  <time/>
                  <pi/>
                </mul>
              </add>
            </sin>
            <cos>
              <add>
                <sin>
                  <time/>
                </sin>
                <div>
                  <sin>
                    <sub>
                      <pi/>
                      <pi/>
                    </sub>
                  </sin>
                  <segment/>
                </div>
              </add>
            </cos>
          </div>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="1.5102825973257148" range="1.6707657059905365" threshold="0.6856299920523576"/>
  </genotype>
  <genotype version="1" fitness="64.86264427485382" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </cos>
        <cos>
          <mul>
            <const value="1.641324146571816"/>
            <const value="0.0"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.7867743294437302"/>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="-0.2730476896406966" range="0.906199947301896" threshold="0.730772585863481"/>
  </genotype>
  <genotype version="1" fitness="64.86264427485382" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <div>
              <time/>
              <cos>
                <const value="1.3532737594188071"/>
              </cos>
            </div>
          </sub>
        </cos>
        <cos>
          <mul>
            <lrf/>
            <const value="0.0"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.7867743294437302"/>
        <mul>
          <adf/>
          <pi/>
        </mul>
      </mul>
    </vertical>
    <sensor orientation="-0.3686296158494704" range="1.848131006253468" threshold="0.7018979412693298"/>
  </genotype>
</population>
