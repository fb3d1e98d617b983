<genotype version="1" fitness="179.97511368904148" generation="76" gait="tumbling" sidewinding_index="0.9876">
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
