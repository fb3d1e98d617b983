<genotype version="1" fitness="257.85456161510973" generation="32" gait="tumbling" sidewinding_index="0.9571">
  <horizontal>
    <sin>
      <sub>
        <add>
          <mul>
            <pi/>
            <mul>
              <time/>
              <const value="1.3532737594188071"/>
            </mul>
          </mul>
          <mul>
            <const value="0.15592489330512516"/>
            <pi/>
          </mul>
        </add>
        <mul>
          <const value="0.5852426829227912"/>
          <segment/>
        </mul>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <cos>
        <const value="0.10548197419385352"/>
      </cos>
    </mul>
  </vertical>
</genotype>
