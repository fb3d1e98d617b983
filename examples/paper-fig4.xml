<!-- The best-of-run program of Tanev, Ray and Shimohara (2006), Fig. 4: GenH = sin(sin(-8) (i - t) + 3 t) / sin(-8), GenV = sin(ADF). -->
<genotype version="1">
  <horizontal>
    <div>
      <sin>
        <add>
          <mul>
            <sin>
              <sub>
                <const value="0.0"/>
                <const value="8.0"/>
              </sub>
            </sin>
            <sub>
              <segment/>
              <time/>
            </sub>
          </mul>
          <mul>
            <const value="3.0"/>
            <time/>
          </mul>
        </add>
      </sin>
      <sin>
        <sub>
          <const value="0.0"/>
          <const value="8.0"/>
        </sub>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <sin>
      <adf/>
    </sin>
  </vertical>
</genotype>
