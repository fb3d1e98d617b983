<population size="6">
  <genotype version="1" fitness="257.85456161510973" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <add>
            <mul>
              <pi/>
              <mul>
                <time/>
                <const value="1.3532737594188071"/>
              </mul>
            </mul>
            <mul>
              <const value="0.15592489330512516"/>
              <pi/>
            </mul>
          </add>
          <mul>
            <const value="0.5852426829227912"/>
            <segment/>
          </mul>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <cos>
          <const value="0.10548197419385352"/>
        </cos>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="230.7012915994184" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <mul>
              <pi/>
              <mul>
                <time/>
                <const value="1.3532737594188071"/>
              </mul>
            </mul>
            <mul>
              <const value="0.5852426829227912"/>
              <const value="1.626078442515778"/>
            </mul>
          </add>
          <mul>
            <const value="0.7427194345546417"/>
            <segment/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <cos>
          <const value="0.9712547593239358"/>
        </cos>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="229.74985091075897" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <mul>
              <pi/>
              <mul>
                <time/>
                <const value="1.3532737594188071"/>
              </mul>
            </mul>
            <mul>
              <const value="0.5852426829227912"/>
              <pi/>
            </mul>
          </add>
          <mul>
            <const value="0.7427194345546417"/>
            <segment/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <cos>
          <const value="0.9712547593239358"/>
        </cos>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="214.97966748902988" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <add>
            <mul>
              <pi/>
              <mul>
                <time/>
                <const value="1.3532737594188071"/>
              </mul>
            </mul>
            <mul>
              <const value="0.5852426829227912"/>
              <pi/>
            </mul>
          </add>
          <mul>
            <const value="0.7427194345546417"/>
            <segment/>
          </mul>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <cos>
          <const value="0.9712547593239358"/>
        </cos>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="209.59038231520552" gait="sidewinding">
    <horizontal>
      <sin>
        <sub>
          <add>
            <mul>
              <pi/>
              <mul>
                <time/>
                <const value="1.3532737594188071"/>
              </mul>
            </mul>
            <mul>
              <const value="0.5852426829227912"/>
              <pi/>
            </mul>
          </add>
          <mul>
            <const value="0.7427194345546417"/>
            <segment/>
          </mul>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <cos>
          <const value="0.5420191969163533"/>
        </cos>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="209.31844890177652" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <add>
            <mul>
              <pi/>
              <mul>
                <time/>
                <const value="1.3532737594188071"/>
              </mul>
            </mul>
            <mul>
              <const value="0.26964810057681676"/>
              <pi/>
            </mul>
          </add>
          <mul>
            <const value="0.7427194345546417"/>
            <segment/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <cos>
          <const value="0.9712547593239358"/>
        </cos>
      </mul>
    </vertical>
  </genotype>
</population>
