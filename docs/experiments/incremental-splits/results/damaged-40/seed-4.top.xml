<population size="6">
  <genotype version="1" fitness="161.7242619280688">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <time/>
            <add>
              <div>
                <const value="1.8224490251224794"/>
                <pi/>
              </div>
              <add>
                <pi/>
                <pi/>
              </add>
            </add>
          </mul>
          <segment/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <pi/>
          <div>
            <pi/>
            <div>
              <adf/>
              <const value="1.447206219665364"/>
            </div>
          </div>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="161.3091637453064">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <time/>
            <add>
              <div>
                <const value="1.8224490251224794"/>
                <pi/>
              </div>
              <add>
                <pi/>
                <pi/>
              </add>
            </add>
          </mul>
          <segment/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.447206219665364"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="161.09630298283474">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <add>
              <div>
                <const value="1.8224490251224794"/>
                <pi/>
              </div>
              <add>
                <pi/>
                <pi/>
              </add>
            </add>
          </mul>
          <segment/>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.530022224024112"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="160.94327020086405">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <add>
              <div>
                <const value="1.8224490251224794"/>
                <pi/>
              </div>
              <add>
                <pi/>
                <pi/>
              </add>
            </add>
          </mul>
          <sub>
            <segment/>
            <cos>
              <const value="0.6382338212265701"/>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.530022224024112"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="159.89880342612554">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <time/>
            <add>
              <div>
                <const value="1.8224490251224794"/>
                <pi/>
              </div>
              <add>
                <pi/>
                <pi/>
              </add>
            </add>
          </mul>
          <segment/>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.530022224024112"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="155.78886813413877">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <add>
              <div>
                <const value="1.8224490251224794"/>
                <pi/>
              </div>
              <add>
                <pi/>
                <pi/>
              </add>
            </add>
          </mul>
          <segment/>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.7338097882691106"/>
        </div>
      </sin>
    </vertical>
  </genotype>
</population>
