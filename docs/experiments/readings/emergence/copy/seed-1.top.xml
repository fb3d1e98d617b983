<population size="6">
  <genotype version="1" fitness="257.30004703333884" gait="rolling">
    <horizontal>
      <div>
        <sin>
          <mul>
            <div>
              <time/>
              <const value="1.9889888966306428"/>
            </div>
            <add>
              <add>
                <pi/>
                <time/>
              </add>
              <pi/>
            </add>
          </mul>
        </sin>
        <time/>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.4817830256231925"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="242.10689151185935" gait="rolling">
    <horizontal>
      <div>
        <sin>
          <mul>
            <div>
              <time/>
              <const value="1.9889888966306428"/>
            </div>
            <add>
              <add>
                <pi/>
                <time/>
              </add>
              <const value="1.545342421243271"/>
            </add>
          </mul>
        </sin>
        <time/>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.4817830256231925"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="235.218294515579" gait="rolling">
    <horizontal>
      <div>
        <sin>
          <mul>
            <div>
              <time/>
              <const value="1.9024309813144615"/>
            </div>
            <add>
              <time/>
              <pi/>
            </add>
          </mul>
        </sin>
        <time/>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.4817830256231925"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="233.36675534958246" gait="rolling">
    <horizontal>
      <div>
        <sin>
          <mul>
            <div>
              <time/>
              <const value="1.9889888966306428"/>
            </div>
            <add>
              <time/>
              <pi/>
            </add>
          </mul>
        </sin>
        <time/>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.371788868442633"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="233.02156890011588" gait="rolling">
    <horizontal>
      <div>
        <sin>
          <mul>
            <div>
              <time/>
              <const value="1.9889888966306428"/>
            </div>
            <add>
              <add>
                <pi/>
                <time/>
              </add>
              <add>
                <const value="0.033057222831879285"/>
                <const value="1.316520958320608"/>
              </add>
            </add>
          </mul>
        </sin>
        <time/>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.6120294984927406"/>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="233.02156890011588" gait="rolling">
    <horizontal>
      <div>
        <sin>
          <mul>
            <div>
              <mul>
                <time/>
                <div>
                  <segment/>
                  <segment/>
                </div>
              </mul>
              <const value="1.9889888966306428"/>
            </div>
            <add>
              <add>
                <pi/>
                <time/>
              </add>
              <add>
                <const value="0.033057222831879285"/>
                <const value="1.316520958320608"/>
              </add>
            </add>
          </mul>
        </sin>
        <time/>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf/>
        <const value="1.6120294984927406"/>
      </mul>
    </vertical>
  </genotype>
</population>
