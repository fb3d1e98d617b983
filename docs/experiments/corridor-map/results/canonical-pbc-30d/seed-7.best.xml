<genotype version="1" fitness="82.34433587957454" generation="62" gait="rolling" sidewinding_index="0.7572">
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
