<!-- A vertical travelling wave (rectilinear, caterpillar-like), no horizontal motion. -->
<genotype version="1">
  <horizontal>
    <const value="0.0"/>
  </horizontal>
  <vertical>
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
            <const value="0.8"/>
            <segment/>
          </mul>
        </add>
      </sin>
    </mul>
  </vertical>
</genotype>
