<genotype version="1" fitness="106.94626648751579" generation="5" gait="sidewinding" sidewinding_index="0.9908">
  <horizontal>
    <sin>
      <sub>
        <sub>
          <sub>
            <const value="0.9700209336615173"/>
            <time/>
          </sub>
          <sub>
            <add>
              <segment/>
              <time/>
            </add>
            <sub>
              <pi/>
              <const value="0.4586707192266264"/>
            </sub>
          </sub>
        </sub>
        <cos>
          <mul>
            <const value="1.4996938619265334"/>
            <const value="1.9439121953533145"/>
          </mul>
        </cos>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <sin>
          <div>
            <pi/>
            <segment/>
          </div>
        </sin>
        <mul>
          <adf/>
          <mul>
            <segment/>
            <const value="1.6322134394554741"/>
          </mul>
        </mul>
      </sub>
      <adf/>
    </sub>
  </vertical>
</genotype>
