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
    <sensor orientation="0.11989684621327545" range="0.7522146526453429" threshold="0.28986473230545573"/>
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
    <sensor orientation="0.11989684621327545" range="0.7522146526453429" threshold="0.2855001551703055"/>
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
    <sensor orientation="0.11989684621327545" range="0.7522146526453429" threshold="0.048312972270890986"/>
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
    <sensor orientation="0.11989684621327545" range="0.7522146526453429" threshold="0.21440757548615225"/>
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
    <sensor orientation="-0.7392325394403088" range="0.8243575042934023" threshold="0.5622158031699546"/>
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
    <sensor orientation="0.3832283796543361" range="0.3304351268447807" threshold="0.5177428982255264"/>
  </genotype>
</population>
