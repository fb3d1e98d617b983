<genotype version="1" fitness="78.10085191307526" generation="45" gait="rolling" sidewinding_index="0.2235">
  <horizontal>
    <sin>
      <mul>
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
        <add>
          <cos>
            <mul>
              <const value="1.8067916485164015"/>
              <const value="0.5412447650023362"/>
            </mul>
          </cos>
          <cos>
            <const value="0.30343973610610275"/>
          </cos>
        </add>
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <time/>
        <sin>
          <mul>
            <pi/>
            <adf/>
          </mul>
        </sin>
      </mul>
      <div>
        <cos>
          <sub>
            <pi/>
            <const value="0.9980564926911917"/>
          </sub>
        </cos>
        <add>
          <pi/>
          <time/>
        </add>
      </div>
    </sub>
  </vertical>
</genotype>
