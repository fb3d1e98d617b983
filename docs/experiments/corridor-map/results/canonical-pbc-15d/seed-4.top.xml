<population size="6">
  <genotype version="1" fitness="79.46661438671049" gait="rolling">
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
                <const value="1.8067916485164015"/>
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
              <lrf/>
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
            <const value="1.2358519959534835"/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.9484506139765037" range="0.4316028506736541" threshold="0.3775416196200554"/>
  </genotype>
  <genotype version="1" fitness="78.22126876133495" gait="rolling">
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
                <const value="1.8067916485164015"/>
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
              <lrf/>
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
            <const value="1.2358519959534835"/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.9484506139765037" range="0.4316028506736541" threshold="0.03689414938504428"/>
  </genotype>
  <genotype version="1" fitness="78.22126876133495" gait="rolling">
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
                <const value="1.8067916485164015"/>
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
              <lrf/>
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
            <const value="1.2358519959534835"/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.9484506139765037" range="0.4316028506736541" threshold="0.03491544376327419"/>
  </genotype>
  <genotype version="1" fitness="77.55017105271342" gait="rolling">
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
                <const value="1.8067916485164015"/>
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
              <lrf/>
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
            <const value="1.2358519959534835"/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.9484506139765037" range="0.4316028506736541" threshold="0.7566807885383944"/>
  </genotype>
  <genotype version="1" fitness="71.30482564880474" gait="rolling">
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
                <const value="1.8067916485164015"/>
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
              <lrf/>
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
            <const value="1.2358519959534835"/>
          </cos>
          <add>
            <const value="1.8197552222891589"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.9484506139765037" range="0.4316028506736541" threshold="0.3172269359465309"/>
  </genotype>
  <genotype version="1" fitness="69.72035750748651" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.7934011782943995"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="0.05414353108838088" range="0.5307826814131433" threshold="0.7658841723003069"/>
  </genotype>
</population>
