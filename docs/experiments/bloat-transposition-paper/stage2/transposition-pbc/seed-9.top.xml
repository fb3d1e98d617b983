<population size="6">
  <genotype version="1" fitness="63.38457678125958" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <add>
                <segment/>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </add>
            </cos>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-1.109129532681699" range="1.8934806368142518" threshold="0.3757673756326138"/>
  </genotype>
  <genotype version="1" fitness="63.38457678125958" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <add>
                <segment/>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </add>
            </cos>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-1.109129532681699" range="0.6657195086898423" threshold="0.49108571358873104"/>
  </genotype>
  <genotype version="1" fitness="63.38457678125958" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <add>
                <segment/>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </add>
            </cos>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-1.109129532681699" range="1.8934806368142518" threshold="0.5958544756936118"/>
  </genotype>
  <genotype version="1" fitness="63.38457678125958" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <add>
                <segment/>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </add>
            </cos>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-1.109129532681699" range="1.5686260959822964" threshold="0.3757673756326138"/>
  </genotype>
  <genotype version="1" fitness="63.38457678125958" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <add>
                <segment/>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </add>
            </cos>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-1.126551794705755" range="0.890624543835804" threshold="0.3757673756326138"/>
  </genotype>
  <genotype version="1" fitness="63.38457678125958" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <add>
                <segment/>
                <mul>
                  <pi/>
                  <time/>
                </mul>
              </add>
            </cos>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-1.109129532681699" range="1.8923557569414964" threshold="0.11118709628079039"/>
  </genotype>
</population>
