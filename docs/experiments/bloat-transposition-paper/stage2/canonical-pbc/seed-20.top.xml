<population size="6">
  <genotype version="1" fitness="69.02234581751435" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <cos>
                <pi/>
              </cos>
            </cos>
            <cos>
              <const value="0.8322908795516735"/>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <const value="1.4439504578595466"/>
          <adf/>
        </mul>
        <div>
          <cos>
            <time/>
          </cos>
          <add>
            <time/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.2598833450931943" range="1.9739478915368192" threshold="0.30628409390889216"/>
  </genotype>
  <genotype version="1" fitness="69.02234581751435" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <cos>
                <pi/>
              </cos>
            </cos>
            <cos>
              <const value="0.8322908795516735"/>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <const value="1.4439504578595466"/>
          <adf/>
        </mul>
        <div>
          <cos>
            <time/>
          </cos>
          <add>
            <time/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.2598833450931943" range="1.741308497926647" threshold="0.30628409390889216"/>
  </genotype>
  <genotype version="1" fitness="69.02234581751435" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <cos>
                <pi/>
              </cos>
            </cos>
            <cos>
              <const value="0.8322908795516735"/>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <const value="1.4439504578595466"/>
          <adf/>
        </mul>
        <div>
          <cos>
            <time/>
          </cos>
          <add>
            <time/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.47472828539586454" range="1.9739478915368192" threshold="0.30628409390889216"/>
  </genotype>
  <genotype version="1" fitness="69.02234581751435" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <cos>
                <pi/>
              </cos>
            </cos>
            <cos>
              <const value="0.8322908795516735"/>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <const value="1.4439504578595466"/>
          <adf/>
        </mul>
        <div>
          <cos>
            <time/>
          </cos>
          <add>
            <time/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.2598833450931943" range="1.1025439280104463" threshold="0.30628409390889216"/>
  </genotype>
  <genotype version="1" fitness="69.02234581751435" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <cos>
                <pi/>
              </cos>
            </cos>
            <cos>
              <const value="0.8322908795516735"/>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <const value="1.4439504578595466"/>
          <adf/>
        </mul>
        <div>
          <cos>
            <time/>
          </cos>
          <add>
            <time/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.9423193922393196" range="1.741308497926647" threshold="0.036685658324503025"/>
  </genotype>
  <genotype version="1" fitness="69.02234581751435" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <cos>
                <pi/>
              </cos>
            </cos>
            <cos>
              <const value="0.8322908795516735"/>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <const value="1.4439504578595466"/>
          <adf/>
        </mul>
        <div>
          <cos>
            <time/>
          </cos>
          <add>
            <time/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.2598833450931943" range="1.4702824002017565" threshold="0.30628409390889216"/>
  </genotype>
</population>
