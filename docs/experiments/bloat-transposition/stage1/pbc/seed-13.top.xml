<population size="6">
  <genotype version="1" fitness="230.34889421847151">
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
        <time/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="84.10761880655609">
    <horizontal>
      <div>
        <sin>
          <sin>
            <mul>
              <pi/>
              <time/>
            </mul>
          </sin>
        </sin>
        <add>
          <sin>
            <sub>
              <const value="0.668120200098987"/>
              <const value="0.8441634753332223"/>
            </sub>
          </sin>
          <sin>
            <cos>
              <segment/>
            </cos>
          </sin>
        </add>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <add>
          <add>
            <pi/>
            <adf/>
          </add>
          <mul>
            <pi/>
            <adf/>
          </mul>
        </add>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="74.03294869117477">
    <horizontal>
      <div>
        <sin>
          <sin>
            <mul>
              <pi/>
              <time/>
            </mul>
          </sin>
        </sin>
        <add>
          <sin>
            <sub>
              <const value="0.4544606007476204"/>
              <const value="0.8441634753332223"/>
            </sub>
          </sin>
          <sin>
            <cos>
              <segment/>
            </cos>
          </sin>
        </add>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <add>
          <add>
            <cos>
              <adf/>
            </cos>
            <sin>
              <adf/>
            </sin>
          </add>
          <mul>
            <pi/>
            <adf/>
          </mul>
        </add>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="55.86068360313313">
    <horizontal>
      <div>
        <div>
          <const value="1.4955803092139202"/>
          <pi/>
        </div>
        <cos>
          <add>
            <time/>
            <segment/>
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <adf/>
        </cos>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="53.4985118877961">
    <horizontal>
      <sin>
        <add>
          <const value="0.5932513742942989"/>
          <add>
            <pi/>
            <add>
              <cos>
                <div>
                  <const value="1.0132348174315269"/>
                  <div>
                    <pi/>
                    <segment/>
                  </div>
                </div>
              </cos>
              <mul>
                <time/>
                <pi/>
              </mul>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="48.178238115234706">
    <horizontal>
      <sin>
        <add>
          <const value="0.5932513742942989"/>
          <add>
            <pi/>
            <add>
              <cos>
                <sub>
                  <div>
                    <time/>
                    <time/>
                  </div>
                  <sin>
                    <sub>
                      <time/>
                      <const value="0.823073317450822"/>
                    </sub>
                  </sin>
                </sub>
              </cos>
              <mul>
                <time/>
                <pi/>
              </mul>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <pi/>
        </cos>
      </sin>
    </vertical>
  </genotype>
</population>
