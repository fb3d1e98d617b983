<genotype version="1" fitness="81.08491396836119" generation="16" gait="rolling" sidewinding_index="0.9989">
  <horizontal>
    <sin>
      <add>
        <time/>
        <add>
          <time/>
          <add>
            <const value="0.8222670566925059"/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <pi/>
                  <const value="0.9051325054108186"/>
                </add>
              </add>
            </add>
          </add>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <add>
        <add>
          <cos>
            <const value="1.3209380037964829"/>
          </cos>
          <add>
            <segment/>
            <time/>
          </add>
        </add>
        <mul>
          <pi/>
          <const value="1.8399068597408592"/>
        </mul>
      </add>
      <adf/>
    </div>
  </vertical>
</genotype>
