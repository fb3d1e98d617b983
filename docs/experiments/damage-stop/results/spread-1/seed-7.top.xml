<population size="6">
  <genotype version="1" fitness="205.9427097079559" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <mul>
              <const value="0.1171200192610875"/>
              <segment/>
            </mul>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="1.1640451431084056"/>
          <adf/>
        </mul>
        <sub>
          <add>
            <adf/>
            <pi/>
          </add>
          <sin>
            <cos>
              <const value="0.1803816918861585"/>
            </cos>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="202.9419028657829" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <mul>
              <const value="0.1171200192610875"/>
              <segment/>
            </mul>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="1.1640451431084056"/>
          <adf/>
        </mul>
        <sub>
          <add>
            <adf/>
            <pi/>
          </add>
          <sin>
            <sub>
              <add>
                <adf/>
                <pi/>
              </add>
              <const value="0.6166629027517352"/>
            </sub>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="199.92487068169302" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <mul>
              <const value="0.1171200192610875"/>
              <segment/>
            </mul>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="1.1640451431084056"/>
          <adf/>
        </mul>
        <sub>
          <add>
            <adf/>
            <pi/>
          </add>
          <sin>
            <sub>
              <add>
                <pi/>
                <time/>
              </add>
              <sin>
                <pi/>
              </sin>
            </sub>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="199.75279161983758" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <mul>
              <const value="0.1171200192610875"/>
              <segment/>
            </mul>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="1.1640451431084056"/>
          <adf/>
        </mul>
        <sub>
          <add>
            <adf/>
            <pi/>
          </add>
          <sin>
            <sub>
              <add>
                <time/>
                <time/>
              </add>
              <const value="0.6166629027517352"/>
            </sub>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="198.42611399304917" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <mul>
              <const value="0.1171200192610875"/>
              <segment/>
            </mul>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="1.1640451431084056"/>
          <adf/>
        </mul>
        <sub>
          <add>
            <adf/>
            <pi/>
          </add>
          <sin>
            <sub>
              <add>
                <time/>
                <add>
                  <time/>
                  <segment/>
                </add>
              </add>
              <adf/>
            </sub>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
  <genotype version="1" fitness="197.10293632543744" gait="sidewinding">
    <horizontal>
      <cos>
        <sub>
          <sub>
            <mul>
              <const value="0.1171200192610875"/>
              <segment/>
            </mul>
            <segment/>
          </sub>
          <div>
            <time/>
            <cos>
              <const value="1.3532737594188071"/>
            </cos>
          </div>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="1.1640451431084056"/>
          <adf/>
        </mul>
        <sub>
          <add>
            <adf/>
            <pi/>
          </add>
          <sin>
            <sub>
              <add>
                <adf/>
                <pi/>
              </add>
              <const value="0.1803816918861585"/>
            </sub>
          </sin>
        </sub>
      </mul>
    </vertical>
  </genotype>
</population>
