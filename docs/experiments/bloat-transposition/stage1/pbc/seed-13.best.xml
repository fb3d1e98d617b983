<genotype version="1" fitness="230.34889421847151" generation="8" gait="sidewinding" sidewinding_index="0.9754">
  <horizontal>
    <cos>
      <add>
        <add>
          <sub>
            <segment/>
            <const value="0.23723346012984114"/>
          </sub>
          <sin>
            <const value="1.4880510388193862"/>
          </sin>
        </add>
        <div>
          <mul>
            <time/>
            <const value="0.7196207205037877"/>
          </mul>
          <mul>
            <const value="0.741435601076345"/>
            <const value="0.15634177638391544"/>
          </mul>
        </div>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <time/>
      <adf/>
    </mul>
  </vertical>
</genotype>
