<population size="6">
  <genotype version="1" fitness="61.22578845342299" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.5412447650023362"/>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.7634692728682535" range="1.9510148392344238" threshold="0.6414776908095794"/>
  </genotype>
  <genotype version="1" fitness="61.22578845342299" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.5412447650023362"/>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.7634692728682535" range="1.9510148392344238" threshold="0.5053916840546092"/>
  </genotype>
  <genotype version="1" fitness="61.22578845342299" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.5412447650023362"/>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.7634692728682535" range="1.9510148392344238" threshold="0.0639093259337307"/>
  </genotype>
  <genotype version="1" fitness="61.22578845342299" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.5412447650023362"/>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.7634692728682535" range="1.9510148392344238" threshold="0.2282809839330786"/>
  </genotype>
  <genotype version="1" fitness="61.22578845342299" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.5412447650023362"/>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="0.9228635001989414" range="1.9510148392344238" threshold="0.6414776908095794"/>
  </genotype>
  <genotype version="1" fitness="61.22578845342299" gait="rolling">
    <horizontal>
      <mul>
        <cos>
          <mul>
            <const value="1.1061965940414746"/>
            <const value="0.5412447650023362"/>
          </mul>
        </cos>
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
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <time/>
        <adf/>
      </mul>
    </vertical>
    <sensor orientation="-0.8444906518686008" range="0.37976976239190663" threshold="0.2282809839330786"/>
  </genotype>
</population>
