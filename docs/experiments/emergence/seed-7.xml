<genotype version="1" fitness="219.5676465317999" generation="76">
  <horizontal>
    <cos>
      <mul>
        <add>
          <segment/>
          <time/>
        </add>
        <sub>
          <const value="0.15173522412548057"/>
          <pi/>
        </sub>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <div>
        <adf/>
        <const value="1.3614675182604998"/>
      </div>
    </sin>
  </vertical>
</genotype>
