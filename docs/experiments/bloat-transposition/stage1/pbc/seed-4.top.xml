<population size="6">
  <genotype version="1" fitness="121.46723692621401">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <pi/>
            <time/>
          </mul>
          <segment/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sub>
            <const value="1.5776721258727324"/>
            <adf/>
          </sub>
          <mul>
            <div>
              <const value="1.21843228361862"/>
              <mul>
                <const value="0.7261082983347398"/>
                <const value="0.8002305220393657"/>
              </mul>
            </div>
            <adf/>
          </mul>
        </add>
      </cos>
    </vertical>
  </genotype>
  <genotype version="1" fitness="98.64317542602464">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <pi/>
            <time/>
          </mul>
          <segment/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <mul>
            <const value="0.7281941514988066"/>
            <adf/>
          </mul>
        </sin>
        <div>
          <const value="1.0669957633250788"/>
          <mul>
            <cos>
              <const value="1.4028138567225918"/>
            </cos>
            <add>
              <pi/>
              <const value="1.616135255955953"/>
            </add>
          </mul>
        </div>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="87.73953997313747">
    <horizontal>
      <cos>
        <sub>
          <add>
            <segment/>
            <const value="0.7807731938652016"/>
          </add>
          <mul>
            <sub>
              <pi/>
              <const value="1.1181108400453081"/>
            </sub>
            <sub>
              <const value="1.0818996454033707"/>
              <time/>
            </sub>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <segment/>
        <div>
          <adf/>
          <pi/>
        </div>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="74.95367656422205">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <pi/>
            <time/>
          </mul>
          <segment/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sub>
            <const value="1.5776721258727324"/>
            <adf/>
          </sub>
          <mul>
            <pi/>
            <adf/>
          </mul>
        </add>
      </cos>
    </vertical>
  </genotype>
  <genotype version="1" fitness="72.01413324343291">
    <horizontal>
      <sin>
        <sub>
          <add>
            <segment/>
            <const value="0.7807731938652016"/>
          </add>
          <mul>
            <sub>
              <pi/>
              <const value="1.1181108400453081"/>
            </sub>
            <sub>
              <const value="1.0818996454033707"/>
              <time/>
            </sub>
          </mul>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <adf/>
          <const value="0.9631360716832731"/>
        </mul>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="61.16579567434656">
    <horizontal>
      <sin>
        <div>
          <segment/>
          <time/>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sin>
            <segment/>
          </sin>
        </cos>
        <sin>
          <cos>
            <time/>
          </cos>
        </sin>
      </div>
    </vertical>
  </genotype>
</population>
