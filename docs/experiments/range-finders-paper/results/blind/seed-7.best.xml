<genotype version="1" fitness="76.35294687313304" generation="45" gait="rolling" sidewinding_index="0.3335">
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
        <pi/>
        <adf/>
      </mul>
      <div>
        <cos>
          <sub>
            <const value="1.8695561326269996"/>
            <add>
              <div>
                <const value="0.9166554438443417"/>
                <segment/>
              </div>
              <mul>
                <time/>
                <adf/>
              </mul>
            </add>
          </sub>
        </cos>
        <segment/>
      </div>
    </sub>
  </vertical>
</genotype>
