<population size="6">
  <genotype version="1" fitness="62.67683919683981" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.6541837620838313"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <div>
            <adf/>
            <sub>
              <sin>
                <lrf/>
              </sin>
              <time/>
            </sub>
          </div>
          <adf/>
        </sub>
      </sin>
    </vertical>
    <sensor orientation="1.0283702238760961" range="1.439026659346509" threshold="0.5475022163599009"/>
  </genotype>
  <genotype version="1" fitness="60.5109677381872" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.6541837620838313"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <div>
            <adf/>
            <sub>
              <pi/>
              <time/>
            </sub>
          </div>
          <adf/>
        </sub>
      </sin>
    </vertical>
    <sensor orientation="1.3919018063942539" range="1.439026659346509" threshold="0.30885880681555405"/>
  </genotype>
  <genotype version="1" fitness="60.5109677381872" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.6541837620838313"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <div>
            <adf/>
            <sub>
              <pi/>
              <time/>
            </sub>
          </div>
          <adf/>
        </sub>
      </sin>
    </vertical>
    <sensor orientation="1.3919018063942539" range="1.439026659346509" threshold="0.1388836311155308"/>
  </genotype>
  <genotype version="1" fitness="60.5109677381872" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.6541837620838313"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <div>
            <adf/>
            <sub>
              <pi/>
              <time/>
            </sub>
          </div>
          <adf/>
        </sub>
      </sin>
    </vertical>
    <sensor orientation="1.3919018063942539" range="0.4316028506736541" threshold="0.35145472253174426"/>
  </genotype>
  <genotype version="1" fitness="60.5109677381872" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.6541837620838313"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <div>
            <adf/>
            <sub>
              <pi/>
              <time/>
            </sub>
          </div>
          <adf/>
        </sub>
      </sin>
    </vertical>
    <sensor orientation="1.3919018063942539" range="0.874499414861771" threshold="0.30526124164759355"/>
  </genotype>
  <genotype version="1" fitness="60.5109677381872" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.6541837620838313"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <div>
            <adf/>
            <sub>
              <pi/>
              <time/>
            </sub>
          </div>
          <adf/>
        </sub>
      </sin>
    </vertical>
    <sensor orientation="0.9360891841638566" range="0.4114780057034849" threshold="0.1388836311155308"/>
  </genotype>
</population>
