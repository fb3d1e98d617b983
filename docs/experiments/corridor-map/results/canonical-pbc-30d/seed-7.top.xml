<population size="6">
  <genotype version="1" fitness="82.34433587957454" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <div>
              <time/>
              <const value="0.2003409467155841"/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="0.39299899888260903" range="1.8047062218421934" threshold="0.5986170907812967"/>
  </genotype>
  <genotype version="1" fitness="82.34433587957454" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <div>
              <time/>
              <const value="0.2003409467155841"/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="0.39299899888260903" range="1.8047062218421934" threshold="0.5050387824303105"/>
  </genotype>
  <genotype version="1" fitness="82.34433587957454" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <div>
              <time/>
              <const value="0.2003409467155841"/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="-1.4992366581794323" range="1.8047062218421934" threshold="0.5050387824303105"/>
  </genotype>
  <genotype version="1" fitness="82.34433587957454" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <div>
              <time/>
              <const value="0.2003409467155841"/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="0.39299899888260903" range="1.255386806968749" threshold="0.5986170907812967"/>
  </genotype>
  <genotype version="1" fitness="82.34433587957454" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <div>
              <time/>
              <const value="0.2003409467155841"/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="0.39299899888260903" range="1.3503717746789643" threshold="0.720068284275216"/>
  </genotype>
  <genotype version="1" fitness="82.34433587957454" gait="rolling">
    <horizontal>
      <cos>
        <add>
          <div>
            <segment/>
            <const value="1.8067916485164015"/>
          </div>
          <mul>
            <pi/>
            <div>
              <time/>
              <const value="0.2003409467155841"/>
            </div>
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf/>
      </sin>
    </vertical>
    <sensor orientation="0.05458599815816689" range="1.3122983648882904" threshold="0.5050387824303105"/>
  </genotype>
</population>
