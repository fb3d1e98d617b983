<genotype version="1" fitness="72.19377909792415" generation="58" gait="rolling" sidewinding_index="0.3475">
  <horizontal>
    <sin>
      <mul>
        <add>
          <cos>
            <sub>
              <sin>
                <pi/>
              </sin>
              <sin>
                <pi/>
              </sin>
            </sub>
          </cos>
          <cos>
            <const value="0.7223444993575918"/>
          </cos>
        </add>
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
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <time/>
        <adf/>
      </mul>
      <div>
        <cos>
          <pi/>
        </cos>
        <add>
          <const value="0.7973922708885579"/>
          <const value="1.7282161393285478"/>
        </add>
      </div>
    </sub>
  </vertical>
  <sensor orientation="-0.843383053932769" range="1.859151755151737" threshold="0.3740286009717945"/>
</genotype>
