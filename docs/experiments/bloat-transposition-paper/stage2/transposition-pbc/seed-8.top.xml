<population size="6">
  <genotype version="1" fitness="61.22578845342299" gait="rolling">
    <horizontal>
      <mul>
        <div>
          <cos>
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
          </cos>
          <cos>
            <mul>
              <const value="0.0"/>
              <pi/>
            </mul>
          </cos>
        </div>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.5412447650023362"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.04868566165918087" range="0.9787524761515597" threshold="0.2658321998712798"/>
  </genotype>
  <genotype version="1" fitness="61.22578845342299" gait="rolling">
    <horizontal>
      <mul>
        <div>
          <cos>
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
          </cos>
          <cos>
            <mul>
              <const value="0.0"/>
              <pi/>
            </mul>
          </cos>
        </div>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.5412447650023362"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.04868566165918087" range="1.710710193834412" threshold="0.2450288558783948"/>
  </genotype>
  <genotype version="1" fitness="61.22578845342299" gait="rolling">
    <horizontal>
      <mul>
        <div>
          <cos>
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
          </cos>
          <cos>
            <mul>
              <const value="0.0"/>
              <pi/>
            </mul>
          </cos>
        </div>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.5412447650023362"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-1.5694774386003147" range="1.710710193834412" threshold="0.2450288558783948"/>
  </genotype>
  <genotype version="1" fitness="61.22578845342299" gait="rolling">
    <horizontal>
      <mul>
        <div>
          <cos>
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
          </cos>
          <cos>
            <mul>
              <const value="0.0"/>
              <pi/>
            </mul>
          </cos>
        </div>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.5412447650023362"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.04868566165918087" range="1.710710193834412" threshold="0.25493374374436484"/>
  </genotype>
  <genotype version="1" fitness="61.22578845342299" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.5412447650023362"/>
          </mul>
        </cos>
        <mul>
          <div>
            <cos>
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
            </cos>
            <cos>
              <mul>
                <const value="0.0"/>
                <pi/>
              </mul>
            </cos>
          </div>
          <cos>
            <mul>
              <const value="0.0"/>
              <pi/>
            </mul>
          </cos>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.07529145331587261" range="0.4763500447959441" threshold="0.25493374374436484"/>
  </genotype>
  <genotype version="1" fitness="61.22578845342299" gait="rolling">
    <horizontal>
      <mul>
        <div>
          <cos>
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
          </cos>
          <cos>
            <mul>
              <const value="0.0"/>
              <pi/>
            </mul>
          </cos>
        </div>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.5412447650023362"/>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.04868566165918087" range="1.4392592114322749" threshold="0.044995693820854936"/>
  </genotype>
</population>
