<genotype version="1" fitness="73.3930108746837" generation="24" gait="rolling" sidewinding_index="0.9979">
  <horizontal>
    <sin>
      <add>
        <const value="0.8222670566925059"/>
        <add>
          <time/>
          <add>
            <const value="0.43356786281993176"/>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <sub>
                    <const value="0.9477216009181264"/>
                    <time/>
                  </sub>
                  <time/>
                </add>
              </add>
            </add>
          </add>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <add>
        <adf/>
        <sub>
          <const value="0.16620624971465414"/>
          <adf/>
        </sub>
      </add>
      <adf/>
    </div>
  </vertical>
</genotype>
