<population size="6">
  <genotype version="1" fitness="100.05687661296245" gait="rolling">
    <horizontal>
      <sin>
        <sin>
          <sin>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <mul>
                    <time/>
                    <const value="1.620001275366973"/>
                  </mul>
                  <div>
                    <time/>
                    <const value="1.8086015025729192"/>
                  </div>
                </add>
              </add>
            </add>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <div>
          <adf/>
          <const value="1.3273333391275028"/>
        </div>
        <cos>
          <const value="1.4159596372639005"/>
        </cos>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="97.31330414121642" gait="rolling">
    <horizontal>
      <sin>
        <sin>
          <sin>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <mul>
                    <time/>
                    <const value="1.620001275366973"/>
                  </mul>
                  <div>
                    <time/>
                    <const value="1.8086015025729192"/>
                  </div>
                </add>
              </add>
            </add>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <pi/>
          <const value="1.3273333391275028"/>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="97.31330414121642" gait="rolling">
    <horizontal>
      <sin>
        <sin>
          <sin>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <mul>
                    <time/>
                    <const value="1.620001275366973"/>
                  </mul>
                  <div>
                    <time/>
                    <const value="1.8086015025729192"/>
                  </div>
                </add>
              </add>
            </add>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <pi/>
          <pi/>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="97.31330414121642" gait="rolling">
    <horizontal>
      <sin>
        <sin>
          <sin>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <mul>
                    <time/>
                    <const value="1.620001275366973"/>
                  </mul>
                  <div>
                    <time/>
                    <const value="1.8086015025729192"/>
                  </div>
                </add>
              </add>
            </add>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <pi/>
          <time/>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="97.31330414121642" gait="rolling">
    <horizontal>
      <sin>
        <sin>
          <sin>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <mul>
                    <time/>
                    <const value="1.620001275366973"/>
                  </mul>
                  <div>
                    <time/>
                    <const value="1.8086015025729192"/>
                  </div>
                </add>
              </add>
            </add>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <adf/>
          <const value="1.2261333368746086"/>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
  <genotype version="1" fitness="97.31330414121642" gait="rolling">
    <horizontal>
      <sin>
        <sin>
          <sin>
            <add>
              <time/>
              <add>
                <time/>
                <add>
                  <mul>
                    <time/>
                    <const value="1.620001275366973"/>
                  </mul>
                  <div>
                    <time/>
                    <const value="1.8086015025729192"/>
                  </div>
                </add>
              </add>
            </add>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <time/>
          <cos>
            <adf/>
          </cos>
        </add>
        <adf/>
      </div>
    </vertical>
  </genotype>
</population>
