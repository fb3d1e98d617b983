<genotype version="1" fitness="61.885890540742786" generation="63" gait="rolling" sidewinding_index="0.3623">
  <horizontal>
    <mul>
      <cos>
        <mul>
          <const value="1.1061965940414746"/>
          <const value="0.3224923524167631"/>
        </mul>
      </cos>
      <cos>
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
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <time/>
      <adf/>
    </mul>
  </vertical>
  <sensor orientation="0.23789544916434324" range="0.4984498426293952" threshold="0.24031347651277604"/>
</genotype>
