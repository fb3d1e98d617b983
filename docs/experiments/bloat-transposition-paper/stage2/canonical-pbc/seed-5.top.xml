<population size="6">
  <genotype version="1" fitness="66.2472935473134" gait="rolling">
    <horizontal>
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
                <pi/>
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
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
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
          <lrf/>
          <add>
            <const value="0.1401413583440858"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.23322645248909524" range="0.18602286841464583" threshold="0.5132922272112506"/>
  </genotype>
  <genotype version="1" fitness="66.2472935473134" gait="rolling">
    <horizontal>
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
                <pi/>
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
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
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
          <lrf/>
          <add>
            <const value="0.1401413583440858"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.23322645248909524" range="0.18602286841464583" threshold="0.5245305586196894"/>
  </genotype>
  <genotype version="1" fitness="66.06942595474965" gait="rolling">
    <horizontal>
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
                <pi/>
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
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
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
          <lrf/>
          <add>
            <const value="0.1401413583440858"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.23322645248909524" range="0.3074445745294143" threshold="0.324782237399781"/>
  </genotype>
  <genotype version="1" fitness="66.00143923257448" gait="rolling">
    <horizontal>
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
                <pi/>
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
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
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
          <lrf/>
          <add>
            <const value="0.1401413583440858"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.6270860343210884" range="0.3074445745294143" threshold="0.5245305586196894"/>
  </genotype>
  <genotype version="1" fitness="56.5050435368009" gait="rolling">
    <horizontal>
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
                <pi/>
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
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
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
          <lrf/>
          <add>
            <div>
              <adf/>
              <div>
                <cos>
                  <pi/>
                </cos>
                <lrf/>
              </div>
            </div>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.23322645248909524" range="0.3074445745294143" threshold="0.324782237399781"/>
  </genotype>
  <genotype version="1" fitness="55.54673139942104" gait="rolling">
    <horizontal>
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
                <pi/>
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
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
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
          <lrf/>
          <add>
            <const value="0.1401413583440858"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.23322645248909524" range="0.3074445745294143" threshold="0.3489313388286431"/>
  </genotype>
</population>
