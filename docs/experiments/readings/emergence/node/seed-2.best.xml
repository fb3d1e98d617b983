<genotype version="1" fitness="292.4957025835061" generation="77" gait="tumbling" sidewinding_index="0.705">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <mul>
            <const value="0.5669500037065507"/>
            <add>
              <div>
                <time/>
                <time/>
              </div>
              <mul>
                <segment/>
                <const value="1.0630748981334517"/>
              </mul>
            </add>
          </mul>
          <sub>
            <sub>
              <time/>
              <sub>
                <pi/>
                <add>
                  <const value="0.26991765654211686"/>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                </add>
              </sub>
            </sub>
            <sin>
              <pi/>
            </sin>
          </sub>
        </sub>
        <sin>
          <const value="1.7780984435807918"/>
        </sin>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf/>
  </vertical>
</genotype>
