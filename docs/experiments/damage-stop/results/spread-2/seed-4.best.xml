<genotype version="1" fitness="228.5567285434421" generation="10" gait="tumbling" sidewinding_index="1.0">
  <horizontal>
    <sin>
      <sub>
        <mul>
          <time/>
          <pi/>
        </mul>
        <sub>
          <div>
            <segment/>
            <segment/>
          </div>
          <sub>
            <mul>
              <const value="1.28229548277948"/>
              <segment/>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.3353096873468608"/>
              </div>
              <sub>
                <pi/>
                <const value="0.22366047567963898"/>
              </sub>
            </sub>
          </sub>
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <adf/>
        <pi/>
      </sub>
    </sin>
  </vertical>
</genotype>
