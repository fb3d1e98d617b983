<genotype version="1" fitness="138.56899253404075" generation="76" gait="rolling" sidewinding_index="0.8886">
  <horizontal>
    <cos>
      <mul>
        <sub>
          <sin>
            <sub>
              <const value="1.3377226456563622"/>
              <time/>
            </sub>
          </sin>
          <add>
            <time/>
            <segment/>
          </add>
        </sub>
        <sin>
          <sub>
            <const value="1.2272644679057074"/>
            <time/>
          </sub>
        </sin>
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <div>
        <mul>
          <mul>
            <adf/>
            <const value="1.0368470410360124"/>
          </mul>
          <sin>
            <time/>
          </sin>
        </mul>
        <cos>
          <time/>
        </cos>
      </div>
    </sin>
  </vertical>
</genotype>
