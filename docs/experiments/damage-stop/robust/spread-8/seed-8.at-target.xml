<genotype version="1" fitness="112.32649382762172" generation="14" gait="rolling" sidewinding_index="0.9978">
  <horizontal>
    <cos>
      <sub>
        <sub>
          <cos>
            <sin>
              <div>
                <const value="0.602708210865968"/>
                <segment/>
              </div>
            </sin>
          </cos>
          <time/>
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
      <adf/>
      <const value="0.48364931778747966"/>
    </mul>
  </vertical>
</genotype>
