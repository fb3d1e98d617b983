<population size="6">
  <genotype version="1" fitness="81.07981435242003" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <sin>
            <add>
              <lrf/>
              <adf/>
            </add>
          </sin>
        </mul>
        <const value="0.5574261117823645"/>
      </sub>
    </vertical>
    <sensor orientation="1.5318366304891629" range="1.0602938307612864" threshold="0.07627618685327356"/>
  </genotype>
  <genotype version="1" fitness="79.18943868925078" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <sin>
              <lrf/>
            </sin>
          </cos>
          <add>
            <const value="1.6472582837711836"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.320748702122275" range="1.0602938307612864" threshold="0.07627618685327356"/>
  </genotype>
  <genotype version="1" fitness="79.18943868925078" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <sin>
              <lrf/>
            </sin>
          </cos>
          <add>
            <const value="1.6472582837711836"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.320748702122275" range="1.0602938307612864" threshold="0.06412684236629622"/>
  </genotype>
  <genotype version="1" fitness="79.18943868925078" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <sin>
              <lrf/>
            </sin>
          </cos>
          <add>
            <const value="1.6472582837711836"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-1.320748702122275" range="1.0602938307612864" threshold="0.10740079223505822"/>
  </genotype>
  <genotype version="1" fitness="75.97994265471866" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <sin>
              <lrf/>
            </sin>
          </cos>
          <add>
            <const value="1.6472582837711836"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="-0.36383781455090736" range="0.8774783591014064" threshold="0.03521707904177021"/>
  </genotype>
  <genotype version="1" fitness="75.87699728315359" gait="rolling">
    <horizontal>
      <sin>
        <mul>
          <add>
            <sub>
              <div>
                <time/>
                <const value="0.6098456747951388"/>
              </div>
              <div>
                <segment/>
                <pi/>
              </div>
            </sub>
            <add>
              <time/>
              <segment/>
            </add>
          </add>
          <add>
            <cos>
              <mul>
                <const value="1.1061965940414746"/>
                <const value="0.5412447650023362"/>
              </mul>
            </cos>
            <cos>
              <div>
                <pi/>
                <pi/>
              </div>
            </cos>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <time/>
          <adf/>
        </mul>
        <div>
          <cos>
            <time/>
          </cos>
          <add>
            <const value="1.6472582837711836"/>
            <adf/>
          </add>
        </div>
      </sub>
    </vertical>
    <sensor orientation="0.19330846635347476" range="0.436537580690866" threshold="0.10740079223505822"/>
  </genotype>
</population>
