<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <sub>
          <segment/>
          <mul>
            <sub>
              <div>
                <const value="0.09634028404319417"/>
                <const value="1.9439121953533145"/>
              </div>
              <add>
                <segment/>
                <time/>
              </add>
            </sub>
            <add>
              <pi/>
              <pi/>
            </add>
          </mul>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.6034218508221405"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.06581228786299875" range="1.3496909574747413" threshold="0.651791626882694"/>
  </genotype>
  <genotype version="1" fitness="97.4133146555001">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <segment/>
            <mul>
              <sub>
                <segment/>
                <time/>
              </sub>
              <add>
                <pi/>
                <pi/>
              </add>
            </mul>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.573019331175399"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.21793850143180005" range="1.184569070554508" threshold="0.036858382835398835"/>
  </genotype>
  <genotype version="1" fitness="97.4133146555001">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <segment/>
            <mul>
              <sub>
                <segment/>
                <time/>
              </sub>
              <add>
                <pi/>
                <pi/>
              </add>
            </mul>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.573019331175399"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.21793850143180005" range="1.184569070554508" threshold="0.7820246885957423"/>
  </genotype>
  <genotype version="1" fitness="97.4133146555001">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <segment/>
            <mul>
              <sub>
                <segment/>
                <time/>
              </sub>
              <add>
                <pi/>
                <pi/>
              </add>
            </mul>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.573019331175399"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.21793850143180005" range="1.2967332328955898" threshold="0.7697738856155459"/>
  </genotype>
  <genotype version="1" fitness="97.4133146555001">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <segment/>
            <mul>
              <sub>
                <segment/>
                <time/>
              </sub>
              <add>
                <pi/>
                <pi/>
              </add>
            </mul>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.573019331175399"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.21793850143180005" range="1.2967332328955898" threshold="0.22549654134802727"/>
  </genotype>
  <genotype version="1" fitness="97.4133146555001">
    <horizontal>
      <mul>
        <cos>
          <sub>
            <segment/>
            <mul>
              <sub>
                <segment/>
                <time/>
              </sub>
              <add>
                <pi/>
                <pi/>
              </add>
            </mul>
          </sub>
        </cos>
        <segment/>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.573019331175399"/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.21793850143180005" range="1.8971189329400766" threshold="0.036858382835398835"/>
  </genotype>
</population>
