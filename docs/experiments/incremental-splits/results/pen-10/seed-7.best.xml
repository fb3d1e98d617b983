<genotype version="1" fitness="81.19741830808614" generation="10">
  <horizontal>
    <mul>
      <sin>
        <const value="0.9137149553239907"/>
      </sin>
      <cos>
        <mul>
          <cos>
            <sub>
              <pi/>
              <time/>
            </sub>
          </cos>
          <add>
            <add>
              <const value="0.20618832110446927"/>
              <pi/>
            </add>
            <add>
              <const value="1.8759183204020633"/>
              <segment/>
            </add>
          </add>
        </mul>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <sub>
        <add>
          <cos>
            <const value="1.1971393534910775"/>
          </cos>
          <time/>
        </add>
        <pi/>
      </sub>
      <sin>
        <adf/>
      </sin>
    </mul>
  </vertical>
</genotype>
