<genotype version="1" fitness="220.98201632042932" generation="74" gait="sidewinding" sidewinding_index="0.9969">
  <horizontal>
    <sin>
      <sin>
        <add>
          <mul>
            <div>
              <const value="1.3649511622613621"/>
              <segment/>
            </div>
            <div>
              <segment/>
              <segment/>
            </div>
          </mul>
          <add>
            <mul>
              <time/>
              <pi/>
            </mul>
            <add>
              <mul>
                <time/>
                <pi/>
              </mul>
              <add>
                <const value="0.7562836424329102"/>
                <segment/>
              </add>
            </add>
          </add>
        </add>
      </sin>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.814882473678637"/>
      <mul>
        <const value="1.746532977574156"/>
        <adf/>
      </mul>
    </mul>
  </vertical>
</genotype>
