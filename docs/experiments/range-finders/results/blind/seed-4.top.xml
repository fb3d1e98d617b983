<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <const value="0.15634177638391544"/>
              <const value="0.5016283854145918"/>
            </div>
            <add>
              <segment/>
              <time/>
            </add>
          </sub>
          <mul>
            <pi/>
            <mul>
              <time/>
              <const value="1.7996308579690568"/>
            </mul>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.3490364288862011"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="109.46496401569232">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <div>
              <const value="0.15634177638391544"/>
              <const value="0.5016283854145918"/>
            </div>
            <add>
              <segment/>
              <time/>
            </add>
          </sub>
          <mul>
            <pi/>
            <mul>
              <time/>
              <const value="1.7996308579690568"/>
            </mul>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.509083750831561"/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="106.99147952786291">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <sin>
              <const value="1.0226551056287232"/>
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
  </genotype>
  <genotype version="1" fitness="106.44706521145675">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <sin>
              <const value="1.6189975820702447"/>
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
  </genotype>
  <genotype version="1" fitness="106.44706521145675">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <segment/>
              <const value="0.23723346012984114"/>
            </sub>
            <sin>
              <const value="1.6189975820702447"/>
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
        <adf/>
        <time/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="101.58288305154505">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <div>
                <const value="1.6877918538903602"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <add>
                  <segment/>
                  <div>
                    <const value="0.602708210865968"/>
                    <const value="0.9531680055501537"/>
                  </div>
                </add>
                <div>
                  <mul>
                    <time/>
                    <const value="0.7196207205037877"/>
                  </mul>
                  <mul>
                    <const value="0.8362307382844432"/>
                    <const value="0.15634177638391544"/>
                  </mul>
                </div>
              </add>
            </sub>
            <mul>
              <time/>
              <const value="0.7196207205037877"/>
            </mul>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
