<genotype version="1" fitness="106.08327647350933" generation="78" gait="sidewinding" sidewinding_index="0.9683">
  <horizontal>
    <cos>
      <mul>
        <mul>
          <add>
            <const value="0.7074741930313262"/>
            <pi/>
          </add>
          <add>
            <time/>
            <segment/>
          </add>
        </mul>
        <sub>
          <const value="0.15173522412548057"/>
          <pi/>
        </sub>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <div>
          <adf/>
          <const value="1.8746285588800322"/>
        </div>
      </sin>
    </sin>
  </vertical>
</genotype>
