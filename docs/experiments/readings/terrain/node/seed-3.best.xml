<genotype version="1" fitness="209.38161315474755" generation="38" gait="sidewinding" sidewinding_index="0.9869">
  <horizontal>
    <cos>
      <add>
        <sub>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <mul>
              <time/>
              <const value="1.2090613770409984"/>
            </mul>
          </add>
          <mul>
            <const value="0.7427194345546417"/>
            <segment/>
          </mul>
        </sub>
        <div>
          <cos>
            <const value="1.1961570131872994"/>
          </cos>
          <pi/>
        </div>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <cos>
        <const value="0.8690277243609388"/>
      </cos>
      <adf/>
    </mul>
  </vertical>
</genotype>
