<genotype version="1" fitness="93.1467824973802" generation="75" gait="sidewinding" sidewinding_index="0.8576">
  <horizontal>
    <sin>
      <mul>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
        <add>
          <cos>
            <mul>
              <const value="1.1061965940414746"/>
              <const value="0.5412447650023362"/>
            </mul>
          </cos>
          <const value="0.5412447650023362"/>
        </add>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <adf/>
      <lrf/>
    </sub>
  </vertical>
  <sensor orientation="-1.3333518075172093" range="0.36946816552722317" threshold="0.4972975540565151"/>
</genotype>
