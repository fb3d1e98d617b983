<population size="6">
  <genotype version="1" fitness="71.57279885740205" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <add>
              <const value="0.764796589302587"/>
              <const value="1.3680638386764519"/>
            </add>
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
    <sensor orientation="-1.552525166027495" range="1.5135901802052487" threshold="0.11751343757626613"/>
  </genotype>
  <genotype version="1" fitness="71.57279885740205" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <add>
              <const value="0.764796589302587"/>
              <const value="1.3680638386764519"/>
            </add>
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
    <sensor orientation="0.3810249014478484" range="1.4885946559363985" threshold="0.44451374014496525"/>
  </genotype>
  <genotype version="1" fitness="71.57279885740205" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <add>
              <const value="0.764796589302587"/>
              <const value="1.3680638386764519"/>
            </add>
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
    <sensor orientation="1.509176088299788" range="1.69932067619333" threshold="0.22026431889832146"/>
  </genotype>
  <genotype version="1" fitness="71.57279885740205" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <add>
              <const value="0.764796589302587"/>
              <const value="1.3680638386764519"/>
            </add>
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
    <sensor orientation="0.520459295289704" range="1.7596854673647506" threshold="0.33520691958889337"/>
  </genotype>
  <genotype version="1" fitness="71.57279885740205" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <add>
              <const value="0.764796589302587"/>
              <const value="1.3680638386764519"/>
            </add>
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
    <sensor orientation="1.432571620994775" range="0.9789177835901952" threshold="0.33520691958889337"/>
  </genotype>
  <genotype version="1" fitness="71.57279885740205" gait="tumbling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <add>
              <const value="0.764796589302587"/>
              <const value="1.3680638386764519"/>
            </add>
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
    <sensor orientation="0.3916576103087315" range="0.5653138006393468" threshold="0.24812029233651797"/>
  </genotype>
</population>
