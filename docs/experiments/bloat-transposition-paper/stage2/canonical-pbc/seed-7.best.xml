<genotype version="1" fitness="70.32227763078723" generation="35" gait="rolling" sidewinding_index="0.2634">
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
              <lrf/>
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
          <const value="1.7306239085498125"/>
        </cos>
        <add>
          <add>
            <add>
              <const value="1.8197552222891589"/>
              <adf/>
            </add>
            <sin>
              <time/>
            </sin>
          </add>
          <sin>
            <time/>
          </sin>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="-1.5542548846527742" range="0.8505365088922301" threshold="0.3901119853214157"/>
</genotype>
