<population size="6">
  <genotype version="1" fitness="115.61230761964036">
    <horizontal>
      <div>
        <sub>
          <sub>
            <cos>
              <const value="1.8075979910763305"/>
            </cos>
            <cos>
              <const value="0.5110623441185869"/>
            </cos>
          </sub>
          <mul>
            <segment/>
            <const value="1.587891433581053"/>
          </mul>
        </sub>
        <mul>
          <mul>
            <sin>
              <sub>
                <sub>
                  <time/>
                  <pi/>
                </sub>
                <segment/>
              </sub>
            </sin>
            <cos>
              <mul>
                <time/>
                <div>
                  <pi/>
                  <const value="0.7856912316050559"/>
                </div>
              </mul>
            </cos>
          </mul>
          <div>
            <pi/>
            <const value="0.7856912316050559"/>
          </div>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <div>
          <const value="0.7334472487448049"/>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="96.78836434112395">
    <horizontal>
      <mul>
        <sin>
          <sub>
            <sub>
              <time/>
              <pi/>
            </sub>
            <segment/>
          </sub>
        </sin>
        <cos>
          <mul>
            <time/>
            <div>
              <pi/>
              <const value="0.7856912316050559"/>
            </div>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.9809733892341639"/>
        <div>
          <const value="0.46662505485288386"/>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="93.74409880812702">
    <horizontal>
      <div>
        <sub>
          <sub>
            <cos>
              <const value="1.8075979910763305"/>
            </cos>
            <cos>
              <const value="0.5110623441185869"/>
            </cos>
          </sub>
          <mul>
            <segment/>
            <const value="1.587891433581053"/>
          </mul>
        </sub>
        <mul>
          <mul>
            <sin>
              <sub>
                <sub>
                  <time/>
                  <pi/>
                </sub>
                <segment/>
              </sub>
            </sin>
            <cos>
              <mul>
                <time/>
                <div>
                  <pi/>
                  <const value="0.7856912316050559"/>
                </div>
              </mul>
            </cos>
          </mul>
          <div>
            <pi/>
            <const value="0.7856912316050559"/>
          </div>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <div>
          <const value="0.46662505485288386"/>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="91.96624769115517">
    <horizontal>
      <mul>
        <sin>
          <sub>
            <sub>
              <time/>
              <pi/>
            </sub>
            <segment/>
          </sub>
        </sin>
        <cos>
          <mul>
            <mul>
              <time/>
              <const value="0.8579712746582859"/>
            </mul>
            <div>
              <pi/>
              <const value="0.7856912316050559"/>
            </div>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <div>
          <const value="0.46662505485288386"/>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="90.16250650206173">
    <horizontal>
      <mul>
        <sin>
          <sub>
            <sub>
              <time/>
              <pi/>
            </sub>
            <segment/>
          </sub>
        </sin>
        <cos>
          <mul>
            <mul>
              <time/>
              <const value="0.8579712746582859"/>
            </mul>
            <div>
              <pi/>
              <const value="0.7856912316050559"/>
            </div>
          </mul>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <div>
          <const value="0.8949604954754311"/>
          <adf/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="87.1781117907018">
    <horizontal>
      <sub>
        <cos>
          <mul>
            <mul>
              <time/>
              <const value="0.8579712746582859"/>
            </mul>
            <div>
              <pi/>
              <const value="0.7856912316050559"/>
            </div>
          </mul>
        </cos>
        <add>
          <sub>
            <sin>
              <div>
                <time/>
                <time/>
              </div>
            </sin>
            <div>
              <const value="1.7546091798412178"/>
              <pi/>
            </div>
          </sub>
          <cos>
            <div>
              <segment/>
              <pi/>
            </div>
          </cos>
        </add>
      </sub>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
  </genotype>
</population>
