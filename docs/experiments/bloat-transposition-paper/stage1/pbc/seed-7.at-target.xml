<genotype version="1" fitness="100.82644047000012" generation="11" gait="rolling" sidewinding_index="0.999">
  <horizontal>
    <div>
      <div>
        <sin>
          <mul>
            <div>
              <time/>
              <pi/>
            </div>
            <sub>
              <time/>
              <const value="0.07937283691800001"/>
            </sub>
          </mul>
        </sin>
        <div>
          <sub>
            <sin>
              <segment/>
            </sin>
            <cos>
              <const value="0.1014192919321224"/>
            </cos>
          </sub>
          <cos>
            <div>
              <segment/>
              <const value="0.22543398344573995"/>
            </div>
          </cos>
        </div>
      </div>
      <sub>
        <sub>
          <div>
            <add>
              <const value="0.6274429440044877"/>
              <pi/>
            </add>
            <cos>
              <segment/>
            </cos>
          </div>
          <sin>
            <sub>
              <time/>
              <const value="1.7652414398038365"/>
            </sub>
          </sin>
        </sub>
        <sin>
          <mul>
            <segment/>
            <segment/>
          </mul>
        </sin>
      </sub>
    </div>
  </horizontal>
  <vertical>
    <div>
      <adf/>
      <add>
        <segment/>
        <sub>
          <const value="1.6136490140789623"/>
          <const value="0.05316791517554953"/>
        </sub>
      </add>
    </div>
  </vertical>
</genotype>
