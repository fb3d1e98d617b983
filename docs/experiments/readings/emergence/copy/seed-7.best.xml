<genotype version="1" fitness="214.85515222299423" generation="76" gait="sidewinding" sidewinding_index="0.9873">
  <horizontal>
    <sin>
      <mul>
        <div>
          <segment/>
          <mul>
            <div>
              <mul>
                <segment/>
                <const value="1.11142033415411"/>
              </mul>
              <div>
                <segment/>
                <const value="1.5239049818190797"/>
              </div>
            </div>
            <segment/>
          </mul>
        </div>
        <sub>
          <sub>
            <segment/>
            <time/>
          </sub>
          <sub>
            <mul>
              <add>
                <const value="1.9950367469433397"/>
                <const value="1.8161006014191914"/>
              </add>
              <sub>
                <div>
                  <const value="0.5194618722957585"/>
                  <pi/>
                </div>
                <sub>
                  <mul>
                    <pi/>
                    <time/>
                  </mul>
                  <const value="1.070931530938424"/>
                </sub>
              </sub>
            </mul>
            <pi/>
          </sub>
        </sub>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <segment/>
    </div>
  </vertical>
</genotype>
