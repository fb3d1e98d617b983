<population size="6">
  <genotype version="1" fitness="75.99463840827354" gait="tumbling">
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
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="1.1631721791898868" range="0.6449526972663552" threshold="0.4737114493070652"/>
  </genotype>
  <genotype version="1" fitness="75.99463840827354" gait="tumbling">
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
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="1.1631721791898868" range="0.9019592949048038" threshold="0.4737114493070652"/>
  </genotype>
  <genotype version="1" fitness="75.99463840827354" gait="tumbling">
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
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="1.1631721791898868" range="0.9019592949048038" threshold="0.2613558115955885"/>
  </genotype>
  <genotype version="1" fitness="75.99463840827354" gait="tumbling">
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
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="1.1631721791898868" range="0.9019592949048038" threshold="0.13545912267496524"/>
  </genotype>
  <genotype version="1" fitness="75.99463840827354" gait="tumbling">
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
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="-1.5275098800017912" range="1.6617543647432607" threshold="0.14104963806056595"/>
  </genotype>
  <genotype version="1" fitness="75.99463840827354" gait="tumbling">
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
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="-0.7008794330267905" range="0.9268523997247422" threshold="0.2994343831684715"/>
  </genotype>
</population>
