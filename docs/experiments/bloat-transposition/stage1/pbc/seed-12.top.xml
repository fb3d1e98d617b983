<population size="6">
  <genotype version="1" fitness="108.51275283799139">
    <horizontal>
      <cos>
        <sub>
          <add>
            <time/>
            <mul>
              <sin>
                <div>
                  <pi/>
                  <pi/>
                </div>
              </sin>
              <time/>
            </mul>
          </add>
          <sub>
            <segment/>
            <time/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="73.50641740577485">
    <horizontal>
      <cos>
        <sub>
          <add>
            <time/>
            <const value="0.8941824982071644"/>
          </add>
          <sub>
            <segment/>
            <time/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="64.12296905748643">
    <horizontal>
      <sin>
        <sub>
          <time/>
          <mul>
            <const value="0.7372745105281178"/>
            <segment/>
          </mul>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="62.48650415131551">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <mul>
            <const value="0.7372745105281178"/>
            <segment/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="54.92872501291085">
    <horizontal>
      <sin>
        <mul>
          <mul>
            <const value="1.5968540557755886"/>
            <segment/>
          </mul>
          <sub>
            <time/>
            <mul>
              <const value="0.7372745105281178"/>
              <segment/>
            </mul>
          </sub>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf/>
          <const value="0.1567289050103835"/>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="54.46412537875407">
    <horizontal>
      <sin>
        <sub>
          <time/>
          <mul>
            <const value="0.7372745105281178"/>
            <segment/>
          </mul>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf/>
          <const value="0.1567289050103835"/>
        </sub>
      </sin>
    </vertical>
  </genotype>
</population>
