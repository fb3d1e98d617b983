<population size="6">
  <genotype version="1" fitness="165.6345223014557">
    <horizontal>
      <cos>
        <sub>
          <div>
            <segment/>
            <add>
              <const value="0.621933987886236"/>
              <const value="0.8874085104145177"/>
            </add>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <sub>
            <adf/>
            <adf/>
          </sub>
          <mul>
            <const value="1.8585427298217059"/>
            <adf/>
          </mul>
        </sub>
      </cos>
    </vertical>
  </genotype>
  <genotype version="1" fitness="93.12267043115291">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <const value="0.4250379038154104"/>
          </add>
          <cos>
            <time/>
          </cos>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <div>
          <sub>
            <time/>
            <const value="0.28628984500233834"/>
          </sub>
          <sub>
            <segment/>
            <const value="0.01377823333938788"/>
          </sub>
        </div>
        <div>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <pi/>
          </sub>
          <sin>
            <adf/>
          </sin>
        </div>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="72.21865573719673">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <const value="0.19939343380391583"/>
          </add>
          <cos>
            <time/>
          </cos>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <div>
          <sub>
            <time/>
            <const value="0.28628984500233834"/>
          </sub>
          <sub>
            <segment/>
            <const value="0.01377823333938788"/>
          </sub>
        </div>
        <div>
          <sub>
            <sub>
              <pi/>
              <segment/>
            </sub>
            <pi/>
          </sub>
          <sin>
            <adf/>
          </sin>
        </div>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="61.31198018272992">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <const value="0.4250379038154104"/>
          </add>
          <cos>
            <time/>
          </cos>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <time/>
          <adf/>
        </add>
      </cos>
    </vertical>
  </genotype>
  <genotype version="1" fitness="46.20960558093751">
    <horizontal>
      <cos>
        <time/>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <mul>
            <add>
              <div>
                <pi/>
                <div>
                  <pi/>
                  <segment/>
                </div>
              </div>
              <const value="1.3718426983302126"/>
            </add>
            <sin>
              <time/>
            </sin>
          </mul>
          <sub>
            <pi/>
            <const value="0.34359662616393516"/>
          </sub>
        </add>
      </cos>
    </vertical>
  </genotype>
  <genotype version="1" fitness="45.844836014665226">
    <horizontal>
      <cos>
        <add>
          <mul>
            <sin>
              <pi/>
            </sin>
            <mul>
              <const value="1.8220930889148634"/>
              <segment/>
            </mul>
          </mul>
          <sin>
            <sin>
              <sub>
                <segment/>
                <const value="1.4301741880798582"/>
              </sub>
            </sin>
          </sin>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <mul>
            <add>
              <div>
                <pi/>
                <div>
                  <pi/>
                  <segment/>
                </div>
              </div>
              <const value="1.3718426983302126"/>
            </add>
            <sin>
              <time/>
            </sin>
          </mul>
          <sub>
            <pi/>
            <const value="0.34359662616393516"/>
          </sub>
        </add>
      </cos>
    </vertical>
  </genotype>
</population>
