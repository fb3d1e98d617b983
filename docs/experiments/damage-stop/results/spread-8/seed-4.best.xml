<genotype version="1" fitness="100.05687661296245" generation="28" gait="rolling" sidewinding_index="0.9938">
  <horizontal>
    <sin>
      <sin>
        <sin>
          <add>
            <time/>
            <add>
              <time/>
              <add>
                <mul>
                  <time/>
                  <const value="1.620001275366973"/>
                </mul>
                <div>
                  <time/>
                  <const value="1.8086015025729192"/>
                </div>
              </add>
            </add>
          </add>
        </sin>
      </sin>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <div>
        <adf/>
        <const value="1.3273333391275028"/>
      </div>
      <cos>
        <const value="1.4159596372639005"/>
      </cos>
    </div>
  </vertical>
</genotype>
