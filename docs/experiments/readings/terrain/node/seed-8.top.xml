<population size="6">
  <genotype version="1" fitness="211.92813358594003" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <pi/>
            <add>
              <div>
                <segment/>
                <const value="1.3532737594188071"/>
              </div>
              <sub>
                <time/>
                <time/>
              </sub>
            </add>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <adf/>
          <pi/>
        </mul>
        <sub>
          <const value="1.448179168612336"/>
          <pi/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="211.92813358594003" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <pi/>
            <add>
              <div>
                <segment/>
                <const value="1.3532737594188071"/>
              </div>
              <sub>
                <time/>
                <time/>
              </sub>
            </add>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <pi/>
          <adf/>
        </mul>
        <sub>
          <const value="1.448179168612336"/>
          <pi/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="209.18046910087472" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <add>
              <pi/>
              <pi/>
            </add>
            <mul>
              <const value="0.7427194345546417"/>
              <segment/>
            </mul>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <div>
          <adf/>
          <const value="1.7124200889583148"/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="195.88530817662362" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <pi/>
            <add>
              <div>
                <segment/>
                <const value="1.3532737594188071"/>
              </div>
              <sub>
                <time/>
                <time/>
              </sub>
            </add>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <pi/>
        <div>
          <adf/>
          <const value="1.7124200889583148"/>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="187.86315254374372" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <pi/>
            <add>
              <div>
                <segment/>
                <const value="1.3532737594188071"/>
              </div>
              <sub>
                <time/>
                <time/>
              </sub>
            </add>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <sub>
          <const value="1.448179168612336"/>
          <pi/>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="176.4102789803852" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <pi/>
            <add>
              <div>
                <segment/>
                <const value="1.3532737594188071"/>
              </div>
              <sub>
                <const value="0.8580290667035673"/>
                <time/>
              </sub>
            </add>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <time/>
      </mul>
    </vertical>
  </genotype>
</population>
