<!-- Lateral undulation: a horizontal travelling wave, no vertical motion. Without anisotropic friction it gets little grip. -->
<genotype version="1">
  <horizontal>
    <mul>
      <const value="0.6"/>
      <sin>
        <add>
          <mul>
            <mul>
              <const value="1.0"/>
              <pi/>
            </mul>
            <time/>
          </mul>
          <mul>
            <const value="0.5"/>
            <segment/>
          </mul>
        </add>
      </sin>
    </mul>
  </horizontal>
  <vertical>
    <const value="0.0"/>
  </vertical>
</genotype>
