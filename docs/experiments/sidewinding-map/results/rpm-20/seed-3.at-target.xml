<genotype version="1" fitness="102.6628404546038" generation="54" gait="sidewinding" sidewinding_index="0.9855">
  <horizontal>
    <div>
      <div>
        <sin>
          <add>
            <const value="1.3450310945131834"/>
            <cos>
              <div>
                <sub>
                  <pi/>
                  <const value="1.19853705110432"/>
                </sub>
                <sub>
                  <segment/>
                  <pi/>
                </sub>
              </div>
            </cos>
          </add>
        </sin>
        <cos>
          <add>
            <const value="1.3450310945131834"/>
            <pi/>
          </add>
        </cos>
      </div>
      <sin>
        <sub>
          <segment/>
          <mul>
            <pi/>
            <time/>
          </mul>
        </sub>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <sub>
          <sub>
            <pi/>
            <pi/>
          </sub>
          <div>
            <pi/>
            <adf/>
          </div>
        </sub>
        <const value="0.15055634622279146"/>
      </sub>
    </sin>
  </vertical>
</genotype>
