<population size="6">
  <genotype version="1" fitness="103.03449542323169">
    <horizontal>
      <sin>
        <sub>
          <div>
            <pi/>
            <time/>
          </div>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <segment/>
                <const value="1.8499913424887666"/>
              </add>
            </add>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <mul>
            <sin>
              <adf/>
            </sin>
            <sub>
              <pi/>
              <const value="1.940978304281621"/>
            </sub>
          </mul>
          <div>
            <sub>
              <pi/>
              <const value="1.940978304281621"/>
            </sub>
            <cos>
              <const value="1.762578388897878"/>
            </cos>
          </div>
        </mul>
        <sub>
          <mul>
            <pi/>
            <sin>
              <adf/>
            </sin>
          </mul>
          <sin>
            <adf/>
          </sin>
        </sub>
      </sub>
    </vertical>
  </genotype>
  <genotype version="1" fitness="90.59487194778312">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <time/>
              <segment/>
            </add>
            <cos>
              <pi/>
            </cos>
          </div>
          <add>
            <mul>
              <time/>
              <const value="1.3154440011289528"/>
            </mul>
            <div>
              <const value="1.42207383030975"/>
              <const value="0.5740710367659341"/>
            </div>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="90.54698303927294">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <time/>
              <segment/>
            </add>
            <cos>
              <pi/>
            </cos>
          </div>
          <add>
            <mul>
              <time/>
              <const value="1.3154440011289528"/>
            </mul>
            <div>
              <const value="1.42207383030975"/>
              <const value="1.3559951060965563"/>
            </div>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="89.87905391689499">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <time/>
              <segment/>
            </add>
            <cos>
              <pi/>
            </cos>
          </div>
          <add>
            <mul>
              <time/>
              <const value="1.3154440011289528"/>
            </mul>
            <div>
              <const value="0.10508660556805349"/>
              <const value="1.3559951060965563"/>
            </div>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="79.4174309312355">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <time/>
              <segment/>
            </add>
            <cos>
              <pi/>
            </cos>
          </div>
          <add>
            <pi/>
            <time/>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="64.71131643536451">
    <horizontal>
      <sin>
        <sub>
          <div>
            <add>
              <time/>
              <segment/>
            </add>
            <cos>
              <time/>
            </cos>
          </div>
          <add>
            <mul>
              <time/>
              <const value="1.3154440011289528"/>
            </mul>
            <div>
              <const value="1.42207383030975"/>
              <const value="1.3559951060965563"/>
            </div>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
</population>
