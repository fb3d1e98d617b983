<genotype version="1" fitness="84.5275236567789" generation="78" gait="rolling" sidewinding_index="0.5553">
  <horizontal>
    <div>
      <mul>
        <const value="1.0730707007811027"/>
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
      </mul>
      <cos>
        <const value="0.0"/>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <const value="0.8765131363530418"/>
      <mul>
        <cos>
          <const value="0.1803816918861585"/>
        </cos>
        <mul>
          <cos>
            <mul>
              <adf/>
              <const value="0.003665690512251407"/>
            </mul>
          </cos>
          <mul>
            <adf/>
            <time/>
          </mul>
        </mul>
      </mul>
    </mul>
  </vertical>
  <sensor orientation="-1.2329090881991092" range="0.9882450358696808" threshold="0.5466039493272242"/>
</genotype>
