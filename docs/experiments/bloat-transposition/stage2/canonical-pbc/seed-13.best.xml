<genotype version="1" fitness="120.0" generation="12" gait="rolling" sidewinding_index="0.2126">
  <horizontal>
    <cos>
      <add>
        <add>
          <sub>
            <segment/>
            <const value="1.4133906299094405"/>
          </sub>
          <sin>
            <const value="1.4880510388193862"/>
          </sin>
        </add>
        <div>
          <mul>
            <time/>
            <const value="0.7196207205037877"/>
          </mul>
          <mul>
            <const value="0.741435601076345"/>
            <const value="0.15634177638391544"/>
          </mul>
        </div>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.6034218508221405"/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="0.3574871406331346" range="1.5854822753654294" threshold="0.7025790083000164"/>
</genotype>
