<population generation="69" size="6">
  <genotype version="1" generation="69" fitness="219.54964499921365" gait="rolling" sidewinding_index="0.9966">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <time/>
          </add>
          <sub>
            <const value="0.15173522412548057"/>
            <pi/>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <adf/>
        <const value="1.6257108375054663"/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" generation="69" fitness="207.92451477133116" gait="rolling" sidewinding_index="0.995">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <time/>
          </add>
          <sub>
            <const value="0.15173522412548057"/>
            <pi/>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <adf/>
          <const value="1.8746285588800322"/>
        </div>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" generation="69" fitness="204.83872451471143" gait="rolling" sidewinding_index="0.995">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <time/>
          </add>
          <sub>
            <const value="0.15173522412548057"/>
            <pi/>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <div>
            <adf/>
            <const value="1.8746285588800322"/>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" generation="69" fitness="204.74405050768678" gait="rolling" sidewinding_index="0.995">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <time/>
          </add>
          <sub>
            <const value="0.15173522412548057"/>
            <pi/>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <div>
            <adf/>
            <const value="1.9731065625718316"/>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" generation="69" fitness="204.6222188000681" gait="rolling" sidewinding_index="0.9951">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <time/>
          </add>
          <sub>
            <const value="0.15173522412548057"/>
            <pi/>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <div>
            <adf/>
            <const value="1.9695874040799188"/>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
  <genotype version="1" generation="69" fitness="203.7669222431683" gait="rolling" sidewinding_index="0.995">
    <horizontal>
      <cos>
        <mul>
          <add>
            <segment/>
            <time/>
          </add>
          <sub>
            <const value="0.15173522412548057"/>
            <pi/>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <div>
            <adf/>
            <const value="1.8241288355333576"/>
          </div>
        </sin>
      </sin>
    </vertical>
  </genotype>
</population>
