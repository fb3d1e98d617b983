<genotype version="1" fitness="126.90864683108276" generation="10" gait="tumbling" sidewinding_index="0.9928">
  <horizontal>
    <sin>
      <div>
        <div>
          <sub>
            <sin>
              <const value="1.6446567281081692"/>
            </sin>
            <time/>
          </sub>
          <cos>
            <pi/>
          </cos>
        </div>
        <cos>
          <const value="1.4595108647899961"/>
        </cos>
      </div>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <segment/>
    </div>
  </vertical>
</genotype>
