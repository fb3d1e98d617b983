<genotype version="1" fitness="118.65327628056137" generation="10" gait="sidewinding" sidewinding_index="0.9945">
  <horizontal>
    <sin>
      <add>
        <segment/>
        <div>
          <time/>
          <const value="0.34885035182435287"/>
        </div>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <mul>
        <div>
          <cos>
            <div>
              <adf/>
              <sin>
                <pi/>
              </sin>
            </div>
          </cos>
          <sin>
            <adf/>
          </sin>
        </div>
        <mul>
          <const value="0.8432067019109661"/>
          <pi/>
        </mul>
      </mul>
    </sin>
  </vertical>
</genotype>
