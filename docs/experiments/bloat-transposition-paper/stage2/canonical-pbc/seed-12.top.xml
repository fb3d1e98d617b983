<population size="6">
  <genotype version="1" fitness="59.96630783014017" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <lrf/>
          <adf/>
        </sub>
        <sub>
          <lrf/>
          <const value="0.02699261720140589"/>
        </sub>
      </div>
    </vertical>
    <sensor orientation="-0.426907529802812" range="1.5161085558658771" threshold="0.6136846886617311"/>
  </genotype>
  <genotype version="1" fitness="59.96630783014017" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <lrf/>
          <adf/>
        </sub>
        <sub>
          <lrf/>
          <const value="0.02699261720140589"/>
        </sub>
      </div>
    </vertical>
    <sensor orientation="-0.426907529802812" range="1.5161085558658771" threshold="0.6145812998553344"/>
  </genotype>
  <genotype version="1" fitness="59.11276477155499" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <lrf/>
          <adf/>
        </sub>
        <sub>
          <lrf/>
          <const value="0.02699261720140589"/>
        </sub>
      </div>
    </vertical>
    <sensor orientation="-0.9757696156705973" range="1.8988305914329067" threshold="0.6532050536379328"/>
  </genotype>
  <genotype version="1" fitness="58.64115221063868" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <lrf/>
          <adf/>
        </sub>
        <sub>
          <lrf/>
          <const value="0.02699261720140589"/>
        </sub>
      </div>
    </vertical>
    <sensor orientation="-0.9757696156705973" range="1.8988305914329067" threshold="0.4648715583796282"/>
  </genotype>
  <genotype version="1" fitness="56.915852341724616" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <mul>
            <const value="1.6878530386877737"/>
            <adf/>
          </mul>
          <adf/>
        </sub>
        <const value="0.1368176033104398"/>
      </div>
    </vertical>
    <sensor orientation="-1.4676221576735329" range="0.3860918126706041" threshold="0.7711395814566336"/>
  </genotype>
  <genotype version="1" fitness="56.915852341724616" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <time/>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <mul>
            <const value="1.6878530386877737"/>
            <adf/>
          </mul>
          <adf/>
        </sub>
        <const value="0.1368176033104398"/>
      </div>
    </vertical>
    <sensor orientation="-1.4676221576735329" range="1.8988305914329067" threshold="0.6532050536379328"/>
  </genotype>
</population>
