<genotype version="1" fitness="121.46723692621401" generation="9" gait="sidewinding" sidewinding_index="0.9398">
  <horizontal>
    <sin>
      <sub>
        <mul>
          <pi/>
          <time/>
        </mul>
        <segment/>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <cos>
      <add>
        <sub>
          <const value="1.5776721258727324"/>
          <adf/>
        </sub>
        <mul>
          <div>
            <const value="1.21843228361862"/>
            <mul>
              <const value="0.7261082983347398"/>
              <const value="0.8002305220393657"/>
            </mul>
          </div>
          <adf/>
        </mul>
      </add>
    </cos>
  </vertical>
</genotype>
