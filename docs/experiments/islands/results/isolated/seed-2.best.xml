<genotype version="1" fitness="176.9619695409451" generation="54" gait="rolling" sidewinding_index="0.9913">
  <horizontal>
    <div>
      <mul>
        <sin>
          <cos>
            <segment/>
          </cos>
        </sin>
        <time/>
      </mul>
      <cos>
        <div>
          <sub>
            <time/>
            <const value="1.3479009582420731"/>
          </sub>
          <cos>
            <sub>
              <const value="1.3768879710041422"/>
              <pi/>
            </sub>
          </cos>
        </div>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <add>
      <mul>
        <add>
          <div>
            <time/>
            <adf/>
          </div>
          <sin>
            <const value="0.02061834086218428"/>
          </sin>
        </add>
        <const value="0.5968089014013251"/>
      </mul>
      <div>
        <sub>
          <mul>
            <const value="0.8151034506784458"/>
            <adf/>
          </mul>
          <mul>
            <const value="0.8151034506784458"/>
            <adf/>
          </mul>
        </sub>
        <sin>
          <segment/>
        </sin>
      </div>
    </add>
  </vertical>
</genotype>
