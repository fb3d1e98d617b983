<population generation="9" size="6">
  <genotype version="1" generation="9" fitness="114.17015918850007" gait="sidewinding" sidewinding_index="0.939">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <time/>
            <const value="1.8791916927144139"/>
          </mul>
          <sub>
            <segment/>
            <time/>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" generation="9" fitness="66.6408652496154" gait="sidewinding" sidewinding_index="0.8639">
    <horizontal>
      <cos>
        <sub>
          <mul>
            <div>
              <segment/>
              <add>
                <cos>
                  <pi/>
                </cos>
                <segment/>
              </add>
            </div>
            <add>
              <time/>
              <time/>
            </add>
          </mul>
          <sub>
            <sub>
              <time/>
              <const value="1.4560565382766582"/>
            </sub>
            <sin>
              <pi/>
            </sin>
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <adf/>
    </vertical>
  </genotype>
  <genotype version="1" generation="9" fitness="63.49470688392373" gait="sidewinding" sidewinding_index="0.9613">
    <horizontal>
      <mul>
        <cos>
          <add>
            <div>
              <const value="1.5499037676749678"/>
              <const value="1.8131387668507357"/>
            </div>
            <cos>
              <segment/>
            </cos>
          </add>
        </cos>
        <mul>
          <sin>
            <add>
              <mul>
                <const value="0.5937442491056559"/>
                <const value="0.0046123986023562935"/>
              </mul>
              <mul>
                <time/>
                <segment/>
              </mul>
            </add>
          </sin>
          <sin>
            <div>
              <const value="0.20527271689529014"/>
              <const value="0.8327109488159687"/>
            </div>
          </sin>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <cos>
            <div>
              <const value="1.986033188418533"/>
              <pi/>
            </div>
          </cos>
          <div>
            <cos>
              <pi/>
            </cos>
            <sub>
              <const value="1.6250061038545873"/>
              <segment/>
            </sub>
          </div>
        </div>
        <div>
          <add>
            <mul>
              <time/>
              <adf/>
            </mul>
            <div>
              <time/>
              <adf/>
            </div>
          </add>
          <sub>
            <sub>
              <const value="1.2330398856871827"/>
              <time/>
            </sub>
            <sub>
              <segment/>
              <time/>
            </sub>
          </sub>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" generation="9" fitness="63.49470688392373" gait="sidewinding" sidewinding_index="0.9613">
    <horizontal>
      <mul>
        <cos>
          <add>
            <div>
              <const value="1.5499037676749678"/>
              <const value="1.8131387668507357"/>
            </div>
            <cos>
              <segment/>
            </cos>
          </add>
        </cos>
        <mul>
          <sin>
            <add>
              <mul>
                <const value="0.5937442491056559"/>
                <const value="0.0046123986023562935"/>
              </mul>
              <mul>
                <time/>
                <segment/>
              </mul>
            </add>
          </sin>
          <sin>
            <div>
              <const value="0.20527271689529014"/>
              <const value="0.8327109488159687"/>
            </div>
          </sin>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <cos>
            <div>
              <const value="0.6710115443272215"/>
              <pi/>
            </div>
          </cos>
          <div>
            <cos>
              <pi/>
            </cos>
            <sub>
              <const value="1.6250061038545873"/>
              <segment/>
            </sub>
          </div>
        </div>
        <div>
          <add>
            <mul>
              <time/>
              <adf/>
            </mul>
            <div>
              <time/>
              <adf/>
            </div>
          </add>
          <sub>
            <sub>
              <const value="1.2330398856871827"/>
              <time/>
            </sub>
            <sub>
              <segment/>
              <time/>
            </sub>
          </sub>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" generation="9" fitness="61.51558799806634" gait="sidewinding" sidewinding_index="0.9355">
    <horizontal>
      <mul>
        <cos>
          <add>
            <div>
              <const value="0.5444983350417731"/>
              <const value="1.8131387668507357"/>
            </div>
            <cos>
              <const value="1.294476334202568"/>
            </cos>
          </add>
        </cos>
        <mul>
          <sin>
            <add>
              <mul>
                <const value="0.5937442491056559"/>
                <const value="0.0046123986023562935"/>
              </mul>
              <mul>
                <time/>
                <segment/>
              </mul>
            </add>
          </sin>
          <sin>
            <div>
              <const value="0.20527271689529014"/>
              <const value="0.8327109488159687"/>
            </div>
          </sin>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <cos>
            <div>
              <const value="1.986033188418533"/>
              <pi/>
            </div>
          </cos>
          <div>
            <cos>
              <pi/>
            </cos>
            <sub>
              <const value="1.6250061038545873"/>
              <segment/>
            </sub>
          </div>
        </div>
        <div>
          <add>
            <mul>
              <time/>
              <adf/>
            </mul>
            <div>
              <time/>
              <adf/>
            </div>
          </add>
          <sub>
            <sub>
              <const value="1.2330398856871827"/>
              <time/>
            </sub>
            <sub>
              <segment/>
              <time/>
            </sub>
          </sub>
        </div>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" generation="9" fitness="57.546680893117646" gait="sidewinding" sidewinding_index="0.9567">
    <horizontal>
      <mul>
        <cos>
          <add>
            <div>
              <const value="1.5499037676749678"/>
              <const value="1.8131387668507357"/>
            </div>
            <cos>
              <const value="1.294476334202568"/>
            </cos>
          </add>
        </cos>
        <mul>
          <sin>
            <add>
              <mul>
                <const value="0.5937442491056559"/>
                <const value="0.0046123986023562935"/>
              </mul>
              <mul>
                <time/>
                <segment/>
              </mul>
            </add>
          </sin>
          <sin>
            <div>
              <const value="0.20527271689529014"/>
              <const value="0.8327109488159687"/>
            </div>
          </sin>
        </mul>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <cos>
            <div>
              <const value="1.986033188418533"/>
              <pi/>
            </div>
          </cos>
          <div>
            <cos>
              <pi/>
            </cos>
            <sub>
              <const value="1.6250061038545873"/>
              <segment/>
            </sub>
          </div>
        </div>
        <div>
          <add>
            <mul>
              <time/>
              <adf/>
            </mul>
            <div>
              <time/>
              <adf/>
            </div>
          </add>
          <sub>
            <sub>
              <const value="1.2330398856871827"/>
              <time/>
            </sub>
            <sub>
              <segment/>
              <time/>
            </sub>
          </sub>
        </div>
      </mul>
    </vertical>
  </genotype>
</population>
