<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <sub>
                <segment/>
                <add>
                  <segment/>
                  <const value="0.015322881378919684"/>
                </add>
              </sub>
              <sub>
                <mul>
                  <lrf/>
                  <lrf/>
                </mul>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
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
    <sensor orientation="0.617353924079505" range="0.24413020906677532" threshold="0.5658927976468561"/>
  </genotype>
  <genotype version="1" fitness="117.35928370138754">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <sub>
                <segment/>
                <add>
                  <segment/>
                  <const value="0.015322881378919684"/>
                </add>
              </sub>
              <sub>
                <mul>
                  <lrf/>
                  <lrf/>
                </mul>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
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
    <sensor orientation="0.617353924079505" range="0.24413020906677532" threshold="0.5483788199739084"/>
  </genotype>
  <genotype version="1" fitness="110.51248199798783">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <sub>
                <segment/>
                <add>
                  <segment/>
                  <const value="0.015322881378919684"/>
                </add>
              </sub>
              <sub>
                <mul>
                  <lrf/>
                  <lrf/>
                </mul>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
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
    <sensor orientation="0.617353924079505" range="0.24413020906677532" threshold="0.16352496455540438"/>
  </genotype>
  <genotype version="1" fitness="110.25142801472921">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <sub>
                <segment/>
                <add>
                  <segment/>
                  <const value="0.015322881378919684"/>
                </add>
              </sub>
              <sub>
                <mul>
                  <lrf/>
                  <lrf/>
                </mul>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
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
    <sensor orientation="0.5476547794178148" range="1.5640822931665215" threshold="0.6495266576024172"/>
  </genotype>
  <genotype version="1" fitness="109.13890484855469">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <sub>
                <segment/>
                <add>
                  <segment/>
                  <const value="0.015322881378919684"/>
                </add>
              </sub>
              <sub>
                <mul>
                  <lrf/>
                  <lrf/>
                </mul>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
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
    <sensor orientation="0.5476547794178148" range="0.24413020906677532" threshold="0.16352496455540438"/>
  </genotype>
  <genotype version="1" fitness="106.34507596505848">
    <horizontal>
      <cos>
        <add>
          <add>
            <sub>
              <sub>
                <segment/>
                <add>
                  <segment/>
                  <const value="0.015322881378919684"/>
                </add>
              </sub>
              <sub>
                <mul>
                  <lrf/>
                  <lrf/>
                </mul>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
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
    <sensor orientation="0.5476547794178148" range="1.4762187868327479" threshold="0.6677387223200244"/>
  </genotype>
</population>
