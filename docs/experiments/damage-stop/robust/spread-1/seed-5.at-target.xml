<genotype version="1" fitness="185.067263464906" generation="0" gait="tumbling" sidewinding_index="0.8848">
  <horizontal>
    <sin>
      <sub>
        <mul>
          <const value="1.9581104448851177"/>
          <time/>
        </mul>
        <sub>
          <div>
            <segment/>
            <const value="1.782254574746251"/>
          </div>
          <sub>
            <time/>
            <const value="1.8972155153142285"/>
          </sub>
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <sin>
          <sub>
            <adf/>
            <pi/>
          </sub>
        </sin>
        <pi/>
      </sub>
    </sin>
  </vertical>
</genotype>
