<genotype version="1" fitness="165.02188059246964" generation="41">
  <horizontal>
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
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <div>
          <adf/>
          <const value="1.9731065625718316"/>
        </div>
      </sin>
    </sin>
  </vertical>
</genotype>
