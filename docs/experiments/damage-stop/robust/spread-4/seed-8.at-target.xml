<genotype version="1" fitness="124.16475812177235" generation="0" gait="sidewinding" sidewinding_index="0.9807">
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
      <mul>
        <cos>
          <const value="0.1803816918861585"/>
        </cos>
        <div>
          <adf/>
          <pi/>
        </div>
      </mul>
      <sub>
        <add>
          <time/>
          <const value="1.6958824251994769"/>
        </add>
        <sin>
          <sin>
            <adf/>
          </sin>
        </sin>
      </sub>
    </mul>
  </vertical>
</genotype>
