<population size="6">
  <genotype version="1" fitness="290.9386224749551" gait="tumbling">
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
              <const value="1.782254574746251"/>
            </div>
            <sub>
              <time/>
              <const value="0.759392874030471"/>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="290.9386224749551" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <pi/>
            <time/>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.782254574746251"/>
            </div>
            <sub>
              <time/>
              <const value="0.759392874030471"/>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="284.093132417602" gait="tumbling">
    <horizontal>
      <sin>
        <sub>
          <mul>
            <pi/>
            <time/>
          </mul>
          <sub>
            <div>
              <segment/>
              <const value="1.8972155153142285"/>
            </div>
            <sub>
              <time/>
              <const value="1.8972155153142285"/>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <sin>
            <adf/>
          </sin>
          <pi/>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="284.093132417602" gait="tumbling">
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
              <const value="1.8972155153142285"/>
            </div>
            <sub>
              <time/>
              <const value="1.8972155153142285"/>
            </sub>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <sin>
            <adf/>
          </sin>
          <pi/>
        </sub>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="261.1504022689209" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <sub>
            <mul>
              <pi/>
              <time/>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.782254574746251"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
          <div>
            <cos>
              <const value="1.1961570131872994"/>
            </cos>
            <pi/>
          </div>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="259.5793959905167" gait="tumbling">
    <horizontal>
      <sin>
        <add>
          <sub>
            <mul>
              <pi/>
              <time/>
            </mul>
            <sub>
              <div>
                <segment/>
                <const value="1.782254574746251"/>
              </div>
              <sub>
                <time/>
                <const value="1.8972155153142285"/>
              </sub>
            </sub>
          </sub>
          <div>
            <cos>
              <const value="1.1961570131872994"/>
            </cos>
            <pi/>
          </div>
        </add>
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
</population>
