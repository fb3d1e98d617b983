<genotype version="1" fitness="83.52957356029306" generation="53" gait="undulation" sidewinding_index="0.6904">
  <horizontal>
    <mul>
      <cos>
        <mul>
          <const value="0.0"/>
          <lrf/>
        </mul>
      </cos>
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
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <mul>
          <adf/>
          <time/>
        </mul>
        <cos>
          <sin>
            <lrf/>
          </sin>
        </cos>
      </mul>
      <cos>
        <sin>
          <const value="0.6594796589621392"/>
        </sin>
      </cos>
    </mul>
  </vertical>
  <sensor orientation="0.22443307909057975" range="1.6157858223671915" threshold="0.2128745488514743"/>
</genotype>
