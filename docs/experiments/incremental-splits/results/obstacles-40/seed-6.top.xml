<population size="6">
  <genotype version="1" fitness="179.97511368904148">
    <horizontal>
      <div>
        <add>
          <sin>
            <segment/>
          </sin>
          <pi/>
        </add>
        <cos>
          <sub>
            <sin>
              <segment/>
            </sin>
            <mul>
              <add>
                <pi/>
                <const value="1.0836123034468506"/>
              </add>
              <time/>
            </mul>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <div>
            <sub>
              <div>
                <segment/>
                <const value="0.8301860388287341"/>
              </div>
              <add>
                <segment/>
                <pi/>
              </add>
            </sub>
            <cos>
              <const value="1.762578388897878"/>
            </cos>
          </div>
          <add>
            <pi/>
            <const value="1.1719033639739167"/>
          </add>
        </sub>
        <mul>
          <adf/>
          <sin>
            <segment/>
          </sin>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="174.2540819531125">
    <horizontal>
      <div>
        <add>
          <time/>
          <segment/>
        </add>
        <cos>
          <sub>
            <sin>
              <segment/>
            </sin>
            <mul>
              <add>
                <pi/>
                <const value="1.0836123034468506"/>
              </add>
              <time/>
            </mul>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <div>
            <sub>
              <div>
                <segment/>
                <const value="0.8301860388287341"/>
              </div>
              <add>
                <segment/>
                <pi/>
              </add>
            </sub>
            <cos>
              <const value="1.762578388897878"/>
            </cos>
          </div>
          <add>
            <pi/>
            <const value="1.1719033639739167"/>
          </add>
        </sub>
        <mul>
          <adf/>
          <sin>
            <segment/>
          </sin>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="170.52050668608373">
    <horizontal>
      <div>
        <add>
          <pi/>
          <const value="1.0836123034468506"/>
        </add>
        <cos>
          <sub>
            <sin>
              <segment/>
            </sin>
            <mul>
              <add>
                <pi/>
                <const value="1.0836123034468506"/>
              </add>
              <time/>
            </mul>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <div>
            <sub>
              <div>
                <segment/>
                <const value="0.8301860388287341"/>
              </div>
              <add>
                <segment/>
                <pi/>
              </add>
            </sub>
            <cos>
              <const value="1.762578388897878"/>
            </cos>
          </div>
          <add>
            <pi/>
            <const value="1.1719033639739167"/>
          </add>
        </sub>
        <mul>
          <adf/>
          <sin>
            <segment/>
          </sin>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="170.52050668608373">
    <horizontal>
      <div>
        <add>
          <sin>
            <add>
              <pi/>
              <mul>
                <pi/>
                <mul>
                  <pi/>
                  <const value="1.8684629002765003"/>
                </mul>
              </mul>
            </add>
          </sin>
          <pi/>
        </add>
        <cos>
          <sub>
            <sin>
              <segment/>
            </sin>
            <mul>
              <add>
                <pi/>
                <const value="1.0836123034468506"/>
              </add>
              <time/>
            </mul>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <div>
            <sub>
              <div>
                <segment/>
                <const value="0.8301860388287341"/>
              </div>
              <add>
                <segment/>
                <pi/>
              </add>
            </sub>
            <cos>
              <const value="1.762578388897878"/>
            </cos>
          </div>
          <add>
            <pi/>
            <const value="1.1719033639739167"/>
          </add>
        </sub>
        <mul>
          <adf/>
          <sin>
            <segment/>
          </sin>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="170.52050668608373">
    <horizontal>
      <div>
        <add>
          <pi/>
          <pi/>
        </add>
        <cos>
          <sub>
            <sin>
              <segment/>
            </sin>
            <mul>
              <add>
                <pi/>
                <const value="1.0836123034468506"/>
              </add>
              <time/>
            </mul>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <div>
            <sub>
              <div>
                <sub>
                  <div>
                    <segment/>
                    <const value="0.8301860388287341"/>
                  </div>
                  <add>
                    <segment/>
                    <pi/>
                  </add>
                </sub>
                <cos>
                  <const value="1.762578388897878"/>
                </cos>
              </div>
              <add>
                <pi/>
                <const value="1.123155460353876"/>
              </add>
            </sub>
            <cos>
              <const value="1.3593670718780118"/>
            </cos>
          </div>
          <sin>
            <pi/>
          </sin>
        </sub>
        <mul>
          <add>
            <sin>
              <add>
                <pi/>
                <const value="1.1719033639739167"/>
              </add>
            </sin>
            <adf/>
          </add>
          <sin>
            <segment/>
          </sin>
        </mul>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="170.52050668608373">
    <horizontal>
      <div>
        <add>
          <sin>
            <add>
              <pi/>
              <mul>
                <pi/>
                <mul>
                  <pi/>
                  <const value="1.8684629002765003"/>
                </mul>
              </mul>
            </add>
          </sin>
          <pi/>
        </add>
        <cos>
          <sub>
            <sin>
              <segment/>
            </sin>
            <mul>
              <add>
                <pi/>
                <const value="1.0836123034468506"/>
              </add>
              <time/>
            </mul>
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <div>
            <sub>
              <div>
                <segment/>
                <const value="0.8301860388287341"/>
              </div>
              <add>
                <segment/>
                <pi/>
              </add>
            </sub>
            <cos>
              <const value="1.762578388897878"/>
            </cos>
          </div>
          <add>
            <pi/>
            <const value="1.1719033639739167"/>
          </add>
        </sub>
        <mul>
          <mul>
            <adf/>
            <const value="0.9829244616102548"/>
          </mul>
          <sin>
            <segment/>
          </sin>
        </mul>
      </mul>
    </vertical>
  </genotype>
</population>
