<population size="6">
  <genotype version="1" fitness="226.03255530277247" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <mul>
                <time/>
                <pi/>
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
          <add>
            <const value="1.929721718187863"/>
            <add>
              <cos>
                <sub>
                  <const value="0.12405259815575032"/>
                  <pi/>
                </sub>
              </cos>
              <add>
                <segment/>
                <sub>
                  <time/>
                  <segment/>
                </sub>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="198.36340045628026" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <mul>
                <const value="0.5852426829227912"/>
                <const value="1.1057580211185156"/>
              </mul>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <sub>
                <segment/>
                <time/>
              </sub>
            </mul>
          </sub>
          <add>
            <const value="1.929721718187863"/>
            <div>
              <const value="1.6683476365539152"/>
              <add>
                <pi/>
                <pi/>
              </add>
            </div>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="197.70529340998402" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <mul>
                <time/>
                <pi/>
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
          <const value="0.46532772952325585"/>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="196.16518090738694" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <mul>
                <const value="0.5852426829227912"/>
                <const value="1.1057580211185156"/>
              </mul>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <add>
            <const value="1.929721718187863"/>
            <div>
              <time/>
              <pi/>
            </div>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="195.82606851112072" gait="sidewinding">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <mul>
                <time/>
                <const value="0.7644026791420195"/>
              </mul>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <const value="0.014403865255025128"/>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="193.98691972741014" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <sub>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <mul>
                <const value="0.5852426829227912"/>
                <pi/>
              </mul>
            </add>
            <mul>
              <sin>
                <add>
                  <const value="0.5316899634219538"/>
                  <pi/>
                </add>
              </sin>
              <segment/>
            </mul>
          </sub>
          <add>
            <const value="1.929721718187863"/>
            <div>
              <time/>
              <add>
                <cos>
                  <pi/>
                </cos>
                <pi/>
              </add>
            </div>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
</population>
