<population size="6">
  <genotype version="1" fitness="120.0">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <sub>
                  <pi/>
                  <segment/>
                </sub>
                <sub>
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
                  <segment/>
                </sub>
              </sub>
              <cos>
                <time/>
              </cos>
            </sub>
            <cos>
              <time/>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <const value="1.4647689312030154"/>
          <time/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.6729248107241668" range="0.15269211394644605" threshold="0.230014853879993"/>
  </genotype>
  <genotype version="1" fitness="114.35209847310202">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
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
                <segment/>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <const value="1.4647689312030154"/>
          <time/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.6729248107241668" range="1.697896685661868" threshold="0.49822045925643316"/>
  </genotype>
  <genotype version="1" fitness="114.35209847310202">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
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
                <segment/>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <const value="1.4647689312030154"/>
          <time/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.6729248107241668" range="1.697896685661868" threshold="0.038294216456581855"/>
  </genotype>
  <genotype version="1" fitness="114.35209847310202">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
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
                <segment/>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <const value="1.4647689312030154"/>
          <time/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.6729248107241668" range="1.697896685661868" threshold="0.5597151274246992"/>
  </genotype>
  <genotype version="1" fitness="114.35209847310202">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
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
                <segment/>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <const value="1.4647689312030154"/>
          <time/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.6729248107241668" range="1.697896685661868" threshold="0.6566522661420182"/>
  </genotype>
  <genotype version="1" fitness="114.35209847310202">
    <horizontal>
      <cos>
        <sub>
          <time/>
          <sub>
            <sub>
              <sub>
                <pi/>
                <segment/>
              </sub>
              <sub>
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
                <segment/>
              </sub>
            </sub>
            <cos>
              <mul>
                <const value="1.4996938619265334"/>
                <const value="1.9439121953533145"/>
              </mul>
            </cos>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <const value="1.4647689312030154"/>
          <time/>
        </mul>
        <adf/>
      </div>
    </vertical>
    <sensor orientation="-0.6729248107241668" range="1.697896685661868" threshold="0.3012840304602569"/>
  </genotype>
</population>
