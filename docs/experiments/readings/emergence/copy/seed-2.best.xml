<genotype version="1" fitness="290.17106219271614" generation="78" gait="sidewinding" sidewinding_index="0.9896">
  <horizontal>
    <cos>
      <sub>
        <mul>
          <div>
            <segment/>
            <const value="0.08075220312866827"/>
          </div>
          <const value="1.4697419532649978"/>
        </mul>
        <sub>
          <sin>
            <mul>
              <const value="0.9685692982877627"/>
              <pi/>
            </mul>
          </sin>
          <mul>
            <pi/>
            <mul>
              <add>
                <const value="1.2388009053920834"/>
                <const value="0.1887887441528271"/>
              </add>
              <time/>
            </mul>
          </mul>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <cos>
        <sin>
          <sub>
            <add>
              <pi/>
              <mul>
                <adf/>
                <segment/>
              </mul>
            </add>
            <sub>
              <div>
                <const value="1.587422419383826"/>
                <const value="1.5325397460107795"/>
              </div>
              <sub>
                <div>
                  <const value="1.587422419383826"/>
                  <segment/>
                </div>
                <sub>
                  <const value="0.007899568676509539"/>
                  <pi/>
                </sub>
              </sub>
            </sub>
          </sub>
        </sin>
      </cos>
      <sin>
        <adf/>
      </sin>
    </mul>
  </vertical>
</genotype>
