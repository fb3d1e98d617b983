<genotype version="1" fitness="300.30493798438187" generation="26" gait="sidewinding" sidewinding_index="0.9871">
  <horizontal>
    <mul>
      <sin>
        <mul>
          <cos>
            <const value="0.8878590428552087"/>
          </cos>
          <add>
            <pi/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <mul>
                    <time/>
                    <pi/>
                  </mul>
                  <add>
                    <mul>
                      <segment/>
                      <const value="0.8598244837080347"/>
                    </mul>
                    <time/>
                  </add>
                </add>
              </add>
            </add>
          </add>
        </mul>
      </sin>
      <mul>
        <div>
          <const value="1.4370166595814393"/>
          <mul>
            <pi/>
            <segment/>
          </mul>
        </div>
        <segment/>
      </mul>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.7242359698152563"/>
      <adf/>
    </mul>
  </vertical>
</genotype>
