<genotype version="1" fitness="155.69742241044125" generation="13" gait="rolling" sidewinding_index="0.9976">
  <horizontal>
    <cos>
      <add>
        <segment/>
        <add>
          <div>
            <const value="0.4121531501482356"/>
            <pi/>
          </div>
          <add>
            <cos>
              <sin>
                <const value="1.8730275895275856"/>
              </sin>
            </cos>
            <sub>
              <sub>
                <segment/>
                <const value="1.2692161465324785"/>
              </sub>
              <div>
                <time/>
                <const value="0.4486423425661008"/>
              </div>
            </sub>
          </add>
        </add>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <const value="1.8227023850969746"/>
      <adf/>
    </div>
  </vertical>
</genotype>
