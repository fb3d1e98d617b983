<genotype version="1" fitness="408.0840459484543" generation="50" gait="tumbling" sidewinding_index="0.9795">
  <horizontal>
    <cos>
      <sub>
        <div>
          <segment/>
          <const value="1.6198874607929237"/>
        </div>
        <sub>
          <sub>
            <const value="0.3294255539373532"/>
            <div>
              <div>
                <cos>
                  <time/>
                </cos>
                <time/>
              </div>
              <pi/>
            </div>
          </sub>
          <add>
            <time/>
            <mul>
              <pi/>
              <time/>
            </mul>
          </add>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <div>
        <adf/>
        <pi/>
      </div>
      <mul>
        <const value="0.3188526579372124"/>
        <mul>
          <sub>
            <mul>
              <cos>
                <pi/>
              </cos>
              <const value="1.4688778405907004"/>
            </mul>
            <sin>
              <sin>
                <adf/>
              </sin>
            </sin>
          </sub>
          <cos>
            <cos>
              <const value="1.2959944699104022"/>
            </cos>
          </cos>
        </mul>
      </mul>
    </div>
  </vertical>
</genotype>
