<genotype version="1" fitness="185.06208270766294" generation="30" gait="sidewinding" sidewinding_index="0.9802">
  <horizontal>
    <cos>
      <mul>
        <sub>
          <sub>
            <const value="0.7019995071566338"/>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
        <cos>
          <const value="0.5937442491056559"/>
        </cos>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <adf/>
        <sub>
          <adf/>
          <pi/>
        </sub>
      </add>
    </sin>
  </vertical>
</genotype>
