<population size="6">
  <genotype version="1" fitness="81.18128630474949" gait="sidewinding">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <const value="0.21982217859197672"/>
          </cos>
          <add>
            <add>
              <cos>
                <lrf/>
              </cos>
              <time/>
            </add>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.8679491935996215" range="1.9082564495571182" threshold="0.21596043654395958"/>
  </genotype>
  <genotype version="1" fitness="78.09231648603594" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <const value="0.21982217859197672"/>
          </cos>
          <add>
            <add>
              <cos>
                <lrf/>
              </cos>
              <time/>
            </add>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.6200062821615195" range="1.9082564495571182" threshold="0.6616977020419185"/>
  </genotype>
  <genotype version="1" fitness="77.65309587510738" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.5412447650023362"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <const value="0.21982217859197672"/>
          </cos>
          <add>
            <add>
              <cos>
                <lrf/>
              </cos>
              <time/>
            </add>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="1.372056955525248" range="1.9082564495571182" threshold="0.004064704368457051"/>
  </genotype>
  <genotype version="1" fitness="77.55803900496058" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <const value="0.21982217859197672"/>
          </cos>
          <add>
            <add>
              <cos>
                <lrf/>
              </cos>
              <time/>
            </add>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.9804876951047384" range="1.9082564495571182" threshold="0.7671935066327704"/>
  </genotype>
  <genotype version="1" fitness="75.86081681264066" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <const value="0.21982217859197672"/>
          </cos>
          <add>
            <add>
              <cos>
                <lrf/>
              </cos>
              <time/>
            </add>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.8679491935996215" range="1.9082564495571182" threshold="0.09382398831907333"/>
  </genotype>
  <genotype version="1" fitness="75.46625417828429" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <const value="0.21982217859197672"/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.3734073885113873" range="1.1507577248233263" threshold="0.13038901977671877"/>
  </genotype>
</population>
