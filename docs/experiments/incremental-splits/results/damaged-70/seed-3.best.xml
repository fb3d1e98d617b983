<genotype version="1" fitness="88.76132393317091" generation="78" gait="rolling" sidewinding_index="0.9222">
  <horizontal>
    <sin>
      <mul>
        <sub>
          <sin>
            <const value="1.0480416125065677"/>
          </sin>
          <add>
            <time/>
            <segment/>
          </add>
        </sub>
        <sin>
          <sub>
            <const value="1.3377226456563622"/>
            <time/>
          </sub>
        </sin>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sin>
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
    </sin>
  </vertical>
</genotype>
