<genotype version="1" fitness="118.51633918525012" generation="53" gait="sidewinding" sidewinding_index="0.9744">
  <horizontal>
    <cos>
      <add>
        <time/>
        <sub>
          <time/>
          <sub>
            <sin>
              <sub>
                <const value="0.705249965820568"/>
                <const value="1.8161223255155075"/>
              </sub>
            </sin>
            <div>
              <segment/>
              <const value="1.8161223255155075"/>
            </div>
          </sub>
        </sub>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <const value="0.06746581426280418"/>
      <adf/>
    </div>
  </vertical>
</genotype>
