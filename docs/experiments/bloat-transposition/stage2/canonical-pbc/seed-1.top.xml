<population size="6">
  <genotype version="1" fitness="112.15681656172633">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <sub>
                <div>
                  <const value="0.5016283854145918"/>
                  <const value="0.5016283854145918"/>
                </div>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
              <mul>
                <time/>
                <pi/>
              </mul>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <sub>
            <pi/>
            <const value="1.7539950350665914"/>
          </sub>
          <adf/>
        </div>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.054340731998043" range="1.5980145365139682" threshold="0.6509509890258378"/>
  </genotype>
  <genotype version="1" fitness="112.15681656172633">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <sub>
                <div>
                  <const value="0.5016283854145918"/>
                  <const value="0.5016283854145918"/>
                </div>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
              <mul>
                <time/>
                <pi/>
              </mul>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <sub>
            <pi/>
            <const value="1.7539950350665914"/>
          </sub>
          <adf/>
        </div>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.054340731998043" range="1.5980145365139682" threshold="0.29761898181286023"/>
  </genotype>
  <genotype version="1" fitness="112.15681656172633">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <sub>
                <div>
                  <const value="0.5016283854145918"/>
                  <const value="0.5016283854145918"/>
                </div>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
              <mul>
                <time/>
                <pi/>
              </mul>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <sub>
            <pi/>
            <const value="1.7539950350665914"/>
          </sub>
          <adf/>
        </div>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.054340731998043" range="1.5980145365139682" threshold="0.16318110466925628"/>
  </genotype>
  <genotype version="1" fitness="112.15681656172633">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <sub>
                <div>
                  <const value="0.5016283854145918"/>
                  <const value="0.5016283854145918"/>
                </div>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
              <mul>
                <time/>
                <pi/>
              </mul>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <sub>
            <pi/>
            <const value="1.7539950350665914"/>
          </sub>
          <adf/>
        </div>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="-1.054340731998043" range="1.5980145365139682" threshold="0.7849354461803861"/>
  </genotype>
  <genotype version="1" fitness="112.15681656172633">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <sub>
                <div>
                  <const value="0.5016283854145918"/>
                  <const value="0.5016283854145918"/>
                </div>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
              <mul>
                <time/>
                <pi/>
              </mul>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <sub>
            <pi/>
            <const value="1.7539950350665914"/>
          </sub>
          <adf/>
        </div>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="0.028655878450619898" range="1.9690279614060922" threshold="0.24494249702683737"/>
  </genotype>
  <genotype version="1" fitness="112.15681656172633">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <sub>
              <sub>
                <div>
                  <const value="0.5016283854145918"/>
                  <const value="0.5016283854145918"/>
                </div>
                <add>
                  <segment/>
                  <time/>
                </add>
              </sub>
              <mul>
                <time/>
                <pi/>
              </mul>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <sub>
            <pi/>
            <const value="1.7539950350665914"/>
          </sub>
          <adf/>
        </div>
        <pi/>
      </mul>
    </vertical>
    <sensor orientation="0.028655878450619898" range="1.5090473904499784" threshold="0.1618503963449584"/>
  </genotype>
</population>
