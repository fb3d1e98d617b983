<genotype version="1" fitness="146.22536165386686" generation="26" gait="sidewinding" sidewinding_index="0.9799">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <pi/>
          <segment/>
        </sub>
        <div>
          <time/>
          <cos>
            <const value="1.3532737594188071"/>
          </cos>
        </div>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <div>
        <adf/>
        <sin>
          <const value="0.5878927423765086"/>
        </sin>
      </div>
      <pi/>
    </mul>
  </vertical>
</genotype>
