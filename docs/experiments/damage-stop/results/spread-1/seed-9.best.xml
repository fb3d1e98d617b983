<genotype version="1" fitness="176.51610768248307" generation="23" gait="sidewinding" sidewinding_index="0.9983">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <sub>
            <const value="1.620001275366973"/>
            <const value="1.3532737594188071"/>
          </sub>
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
      <mul>
        <pi/>
        <adf/>
      </mul>
      <sub>
        <add>
          <const value="1.4084853944845432"/>
          <sin>
            <const value="0.34122282392395764"/>
          </sin>
        </add>
        <sin>
          <pi/>
        </sin>
      </sub>
    </mul>
  </vertical>
</genotype>
