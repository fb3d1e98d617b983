<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <pi/>
          <sub>
            <time/>
            <lrf/>
          </sub>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="1.495574891624392" range="1.943075848497545" threshold="0.15791397073252306"/>
  </genotype>
  <genotype version="1" fitness="118.80293098731188">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="0.6246630522209415"/>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="0.9065032169733556" range="1.7528033722228105" threshold="0.3071572887885293"/>
  </genotype>
  <genotype version="1" fitness="118.80293098731188">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="0.6246630522209415"/>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="0.9065032169733556" range="1.7528033722228105" threshold="0.6391787574617779"/>
  </genotype>
  <genotype version="1" fitness="118.80293098731188">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="0.6246630522209415"/>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="0.9065032169733556" range="1.7528033722228105" threshold="0.41631962867493344"/>
  </genotype>
  <genotype version="1" fitness="118.80293098731188">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="0.6246630522209415"/>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="0.9065032169733556" range="1.7528033722228105" threshold="0.6712372105435965"/>
  </genotype>
  <genotype version="1" fitness="118.80293098731188">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="0.5016283854145918"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <mul>
              <time/>
              <pi/>
            </mul>
          </sub>
          <mul>
            <time/>
            <pi/>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <const value="0.6246630522209415"/>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.7894953314598832" range="1.7109917188128776" threshold="0.41631962867493344"/>
  </genotype>
</population>
