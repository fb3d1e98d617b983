<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="1.4133906299094405"/>
            </sub>
            <sin>
              <const value="1.4880510388193862"/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.6034218508221405"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.3574871406331346" range="1.5854822753654294" threshold="0.7025790083000164"/>
  </genotype>
  <genotype version="1" fitness="117.14447124661739">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="1.9408564459761395"/>
            </sub>
            <sin>
              <const value="1.4880510388193862"/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.3574871406331346" range="0.6519513791735273" threshold="0.37868107035180926"/>
  </genotype>
  <genotype version="1" fitness="100.40328759048558">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <sin>
              <const value="1.4880510388193862"/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <add>
          <adf/>
          <adf/>
        </add>
      </mul>
    </vertical>
    <sensor orientation="0.3574871406331346" range="0.9327320898765006" threshold="0.5910753164504202"/>
  </genotype>
  <genotype version="1" fitness="100.37175692197451">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <time/>
            </sub>
            <sin>
              <const value="1.059111202946235"/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.3574871406331346" range="0.9327320898765006" threshold="0.5652699694287022"/>
  </genotype>
  <genotype version="1" fitness="100.37175692197451">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <time/>
            </sub>
            <sin>
              <const value="1.059111202946235"/>
            </sin>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.3574871406331346" range="0.10499843188996948" threshold="0.20936614105128887"/>
  </genotype>
  <genotype version="1" fitness="99.76998153611935">
    <horizontal>
      <cos>
        <add>
          <add>
            <segment/>
            <const value="1.9858486451713628"/>
          </add>
          <div>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
            <mul>
              <const value="0.741435601076345"/>
              <const value="0.15634177638391544"/>
            </mul>
          </div>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.3574871406331346" range="0.10499843188996948" threshold="0.7150321255967627"/>
  </genotype>
</population>
