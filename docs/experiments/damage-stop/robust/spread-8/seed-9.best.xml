<genotype version="1" fitness="103.58989747399325" generation="3" gait="rolling" sidewinding_index="0.9977">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <time/>
          <pi/>
        </mul>
        <sub>
          <sin>
            <mul>
              <const value="0.21921900274528205"/>
              <segment/>
            </mul>
          </sin>
          <time/>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <adf/>
      <const value="0.5865597836000342"/>
    </mul>
  </vertical>
</genotype>
