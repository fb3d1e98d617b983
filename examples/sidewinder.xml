<!-- Hand-written sidewinding gait: GenH = 0.5 sin(2 pi t + 0.6 i), GenV = 0.3 sin(2 pi t + 0.6 i + pi/2). -->
<genotype version="1">
  <horizontal>
    <mul>
      <const value="0.5"/>
      <sin>
        <add>
          <mul>
            <mul>
              <const value="2.0"/>
              <pi/>
            </mul>
            <time/>
          </mul>
          <mul>
            <const value="0.6"/>
            <segment/>
          </mul>
        </add>
      </sin>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <const value="0.3"/>
      <sin>
        <add>
          <add>
            <mul>
              <mul>
                <const value="2.0"/>
                <pi/>
              </mul>
              <time/>
            </mul>
            <mul>
              <const value="0.6"/>
              <segment/>
            </mul>
          </add>
          <div>
            <pi/>
            <const value="2.0"/>
          </div>
        </add>
      </sin>
    </mul>
  </vertical>
</genotype>
