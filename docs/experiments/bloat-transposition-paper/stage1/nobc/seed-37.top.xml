<population size="6">
  <genotype version="1" fitness="101.84860001971121" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <sub>
            <segment/>
            <const value="0.054867851177519356"/>
          </sub>
          <sin>
            <sin>
              <time/>
            </sin>
          </sin>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <add>
            <pi/>
            <adf/>
          </add>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="93.58985273406556" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <sub>
            <const value="0.48270983472830986"/>
            <segment/>
          </sub>
          <sin>
            <time/>
          </sin>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="0.47821172642758336"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="91.27777386550046" gait="rolling">
    <horizontal>
      <cos>
        <mul>
          <sub>
            <div>
              <time/>
              <pi/>
            </div>
            <add>
              <time/>
              <segment/>
            </add>
          </sub>
          <sin>
            <sin>
              <time/>
            </sin>
          </sin>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.5539235055547154"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="88.54629863518761" gait="sidewinding">
    <horizontal>
      <sin>
        <cos>
          <sub>
            <div>
              <time/>
              <const value="0.3588771444574814"/>
            </div>
            <add>
              <const value="0.46414357876206047"/>
              <segment/>
            </add>
          </sub>
        </cos>
      </sin>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" fitness="83.16245063190262" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <sub>
            <segment/>
            <const value="0.054867851177519356"/>
          </sub>
          <sin>
            <time/>
          </sin>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="0.47821172642758336"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" fitness="74.5479066275436" gait="sidewinding">
    <horizontal>
      <cos>
        <mul>
          <segment/>
          <mul>
            <cos>
              <time/>
            </cos>
            <const value="1.2700271961331775"/>
          </mul>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="0.47821172642758336"/>
        </div>
      </sin>
    </vertical>
  </genotype>
</population>
