<genotype version="1" fitness="257.516549191876" generation="13" gait="tumbling" sidewinding_index="0.9073">
  <horizontal>
    <sin>
      <sub>
        <mul>
          <time/>
          <pi/>
        </mul>
        <sub>
          <div>
            <segment/>
            <const value="1.782254574746251"/>
          </div>
          <sub>
            <time/>
            <const value="1.3532737594188071"/>
          </sub>
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <adf/>
        <pi/>
      </sub>
    </sin>
  </vertical>
</genotype>
